"""TILDE: relational decision trees learned from interpretations, ACE's files in and out.

* :class:`TreeLearner` (scikit-learn style), :func:`cross_validate`, :func:`clone`;
* :class:`Dataset` (examples and background kept in Prolog; ACE's ``.s``/``.kb``/``.bg``
  or Python :class:`Example` objects), :class:`Settings` and :func:`read_settings`;
* :func:`save_model`, :func:`load_program`, :func:`program_predict` and
  :func:`program_predict_keys` for the saved Prolog programs;
* :mod:`relnav.tilde.synth`: generated data sets in ACE's layouts.

The names are imported from their submodules on first use (:func:`relnav.facade.lazy_facade`):

>>> from relnav.tilde import TreeLearner
>>> TreeLearner.__module__
'relnav.tilde.learner'
"""
from ..facade import lazy_facade

__getattr__, __dir__, __all__ = lazy_facade(__name__, {
    "data": ("Dataset", "Example"),
    "export": ("load_program", "program_predict", "program_predict_keys", "save_model"),
    "learner": ("CVResult", "TreeLearner", "clone", "cross_validate"),
    "settings": ("Settings", "read_settings"),
})

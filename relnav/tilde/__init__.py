"""TILDE: relational decision trees learned from interpretations, ACE's files in and out.

* :class:`TreeLearner` (scikit-learn style), :func:`cross_validate`, :func:`clone`;
* :class:`Dataset` (examples and background kept in Prolog; ACE's ``.s``/``.kb``/``.bg``
  or Python :class:`Example` objects), :class:`Settings` and :func:`read_settings`;
* :func:`save_model`, :func:`load_program`, :func:`program_predict` and
  :func:`program_predict_keys` for the saved Prolog programs;
* :mod:`relnav.tilde.synth`: generated data sets in ACE's layouts.
"""
from .data import Dataset, Example
from .export import load_program, program_predict, program_predict_keys, save_model
from .learner import CVResult, TreeLearner, clone, cross_validate
from .settings import Settings, read_settings

__all__ = [
    "CVResult", "Dataset", "Example", "Settings", "TreeLearner", "clone", "cross_validate",
    "load_program", "program_predict", "program_predict_keys", "read_settings", "save_model",
]

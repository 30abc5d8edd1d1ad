"""Reinforcement learning of T-R programs (Nilsson 2000, §VIII).

* :class:`PrototypeLearner` -- migrating prototype points (§VIII-D), primed by a teacher
  (:func:`prime_backwards`) on Botworld's nine inputs (:func:`nilsson_features`);
* :class:`TRNet` -- T-R nets (§VIII-B/C), Q-learned by :func:`train_trnet`; :class:`TabularQ`
  as a calibration;
* :func:`program_text` exports learned rules as a T-R program, :func:`run_program` runs one
  with the T-R interpreter, :func:`empirical_regression` measures its regression property;
* :func:`prototype_session`, :func:`trnet_botworld_session`, :func:`trnet_corner_session`
  are the sessions of ``relnav tr rl``.

The learners take the world they learn in as an argument (Gymnasium style); the names are
imported from their submodules on first use (:func:`relnav.facade.lazy_facade`).
"""
from ..facade import lazy_facade

__getattr__, __dir__, __all__ = lazy_facade(__name__, {
    "botworld_rl": ("GreedyEvaluator", "nilsson_features", "prime_backwards"),
    "episodes": ("EpisodeResult", "run_learning_episode", "run_policy_episode", "success_rate"),
    "export": ("LinearRule", "program_text", "prototype_rules", "rules_policy"),
    "prototypes": ("PrototypeLearner",),
    "qlearning": ("TabularQ", "train_trnet"),
    "regression": ("RegressionReport", "empirical_model", "empirical_regression", "prolog_check"),
    "sessions": ("prototype_session", "trnet_botworld_session", "trnet_corner_session"),
    "tr_run": ("FeatureWorld", "run_program"),
    "trnet": ("TRNet", "calibrate_rules"),
})

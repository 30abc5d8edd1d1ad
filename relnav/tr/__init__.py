"""Teleo-reactive programs (Nilsson 2000): data format, interpreter, analysis, Squish.

* :mod:`relnav.tr.program`     — the T-R program file format, safe loading, validation.
* :mod:`relnav.tr.interpreter` — tick-based execution; conditions answered by Prolog
  (``prolog/relnav_tr.pl``), one query per tick for the whole call stack.
* :mod:`relnav.tr.analysis`    — regression property and completeness against an action model.
* :mod:`relnav.tr.squish`      — Squish: learning T-R programs from teacher runs (numpy only).
* :mod:`relnav.tr.demos`       — teacher runs as CSV files.
* :mod:`relnav.tr.cli`         — ``relnav tr run|demos|learn|check``.
"""

"""Fuzzing relnav's command line over every input kind it reads.

:mod:`.worker` runs one CLI invocation in-process in a long-lived child process
(SWI-Prolog started once); :mod:`.runner` feeds cases to such children under a
wall-clock limit and classifies each outcome; :mod:`.cases` holds the hypothesis
strategies, one per input kind, including the reproducers of issue 12.
``python -m tests.fuzz`` (``make fuzz``) runs the long campaign and prints the table.
"""

"""Validation: every number and claim of the thesis beside what feeddrive computes.

:mod:`~feeddrive.validate.report` builds the report (``feeddrive validate thesis``),
:mod:`~feeddrive.validate.claims` checks the simulation claims by running the studies (one
evaluator per claim in :mod:`~feeddrive.validate.evaluators`) and
:mod:`~feeddrive.validate.tables` handles tables 5.4-5.5. The top of the layering: it uses
the studies, the drive loop and the machine.

Modules: ``report`` (:func:`validate_thesis`, :func:`read_thesis_csv`) · ``claims`` ·
``evaluators`` · ``tables``.
"""

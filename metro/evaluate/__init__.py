"""Evaluation: roundness, filtering, harmonics and the machine diagnosis.

:mod:`~metro.evaluate.roundness` gives the radial profile and RON values against a fitted or
nominal circle, :mod:`~metro.evaluate.filter` the Gaussian UPR filter,
:mod:`~metro.evaluate.harmonics` the harmonic content, :mod:`~metro.evaluate.diagnose` the
ballbar-style diagnosis and :mod:`~metro.evaluate.servo` the X/Y servo-mismatch reading, which
inverts the steady response of the position loops in :mod:`~metro.evaluate.loop`. Builds on
:mod:`metro.fit`.

Modules: ``roundness`` · ``filter`` · ``harmonics`` · ``diagnose`` · ``loop`` · ``servo``.
"""

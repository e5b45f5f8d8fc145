"""The drive loop: the sampled-data simulation of the feed drives.

The simulator's constants come from a preset (:mod:`~feeddrive.drive.drives`); the analog
part (:mod:`~feeddrive.drive.plant`, advanced by :mod:`~feeddrive.drive.stepper`) runs under
the CNC's digital P/D/feed-forward law, every Ts on the quantised position; one full
step written once (:mod:`~feeddrive.drive.scalar_loop`) and compiled by numba
(:mod:`~feeddrive.drive.compiled_loop`); :func:`~feeddrive.drive.simulate.simulate` batches
it over parameter sets and returns a :class:`~feeddrive.drive.simresult.SimulationResult`.
:mod:`~feeddrive.drive.model` is the linear model with python-control (its result
:mod:`~feeddrive.drive.loop_analysis`), and :mod:`~feeddrive.drive.stability` the stability
probe. Builds on :mod:`feeddrive.machine`.

Modules: ``drives`` (:func:`drives_from_machine`) · ``plant`` · ``stepper`` · ``scalar_loop`` ·
``compiled_loop`` · ``vector_loop`` · ``loop_state`` · ``stream`` · ``checks`` · ``simulate``
· ``simresult`` · ``stability`` · ``model`` · ``loop_analysis``.
"""

"""The machine: presets, unit conversions and the constants derived from them.

A TOML preset (:mod:`~feeddrive.machine.params`) holds one X/Y feed drive as the thesis
describes it (motor, amplifier, speed loop, ball screw, table, controller gains; the tables in
:mod:`~feeddrive.machine.sections`). From it
:mod:`~feeddrive.machine.derived` computes the thesis's constants (Ub, Ka, tau, K1, ...),
:mod:`~feeddrive.machine.moments` the resistance moments and inertia. Every conversion between panel
units and SI lives in :mod:`~feeddrive.machine.units`. Nothing here imports the rest of
feeddrive.

Modules: ``params`` (:func:`load_machine`, ``Machine``) · ``sections`` (``Motor``, ...,
``Controller``, ``Axis``: the validated tables) · ``units`` · ``derived`` · ``moments`` ·
``inertia_rule`` (which inertia the mechanics use: the one default, ``total``) ·
``program_setup`` (what the CNC brings to a program: parameters, kerf table, home, corner
model).
"""

"""The contour: how far the drives' path is from the programmed one, and where the part is.

:mod:`~feeddrive.contour.error` gives the signed contour error of a tool path against the
programmed path; :mod:`~feeddrive.contour.loops` finds the closed cut contours of a program
and which side of them the material is on (the sign convention
:func:`~feeddrive.contour.loops.material_sign`). Builds on :mod:`feeddrive.cnc.path`.

Modules: ``error`` (:func:`contour_error`) · ``loops``.
"""

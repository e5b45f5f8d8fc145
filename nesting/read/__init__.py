"""Reading plans: DXF drawings (exact geometry) and plan images, into a :class:`~nesting.plan.Plan`.

:mod:`~nesting.read.dxf` reads DXF with ezdxf (arcs exact, loose segments chained, units never
guessed), flattening curves with :mod:`~nesting.read.curves`. :mod:`~nesting.read.raster`
reads images through :mod:`~nesting.read.imageio` (header first, then pixels) and
:mod:`~nesting.read.raster_segment` (levels, style, contour hierarchy, coverage areas).

Modules: ``dxf`` (:func:`read_dxf`) · ``curves`` · ``raster`` (:func:`read_plan_image`) ·
``imageio`` · ``raster_segment``.
"""

"""Reading plans: DXF drawings (exact geometry) and plan images, into a :class:`~nesting.plan.Plan`.

:mod:`~nesting.read.dxf` reads DXF with ezdxf (arcs exact, loose segments chained, units never
guessed): :mod:`~nesting.read.dxf_entities` walks and flattens the entities (curves with
:mod:`~nesting.read.curves`), :mod:`~nesting.read.dxf_loops` chains the pieces into closed
contours. :mod:`~nesting.read.raster` reads images through :mod:`~nesting.read.imageio` (header
first, then pixels), takes the scale from :mod:`~nesting.read.raster_scale`, segments with
:mod:`~nesting.read.raster_mask` (levels, style, contour tree),
:mod:`~nesting.read.raster_segment` (contour hierarchy) and :mod:`~nesting.read.raster_coverage`
(coverage areas), and converts to mm with :mod:`~nesting.read.raster_geometry`.

Modules: ``dxf`` (:func:`read_dxf`) · ``dxf_entities`` · ``dxf_loops`` · ``curves`` ·
``raster`` (:func:`read_plan_image`) · ``raster_scale`` · ``imageio`` · ``raster_mask`` ·
``raster_segment`` · ``raster_coverage`` · ``raster_geometry``.
"""

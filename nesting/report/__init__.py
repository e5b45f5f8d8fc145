"""Reports of a plan: documents, plots, the segmentation overlay and an exact renderer.

:mod:`~nesting.report.report` builds the JSON and Markdown of ``analyze`` and ``quote``;
:mod:`~nesting.report.plot` and :mod:`~nesting.report.overlay` draw (never shown or saved
here); :mod:`~nesting.report.render` renders exact geometry into grey images with exact
coverage (for tests and benchmarks of the image reader).

Modules: ``report`` · ``plot`` · ``overlay`` · ``render``.
"""

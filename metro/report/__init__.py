"""Reports: a measured circle evaluated end to end, written up, and its plots.

:mod:`~metro.report.report` evaluates a circle, :mod:`~metro.report.document` writes it
up (JSON document and Markdown); :mod:`~metro.report.plots`,
:mod:`~metro.report.compare_plots` and :mod:`~metro.report.servo_plots` draw (matplotlib,
imported only when plotting). The top of metro's layering.

Modules: ``report`` · ``document`` · ``plots`` · ``compare_plots`` · ``servo_plots``.
"""

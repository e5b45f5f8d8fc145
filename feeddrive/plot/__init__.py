"""Plots, one module per result kind (matplotlib, imported only when plotting).

Functions take a result and return a figure; only the CLI saves figures. A result's
``.plot()`` imports its module here lazily, the one upward import the layering allows.

Modules: ``corner`` · ``model`` · ``path`` · ``program`` · ``sim`` · ``tune`` · ``validate``.
"""

"""``python -m metro``: the same as the ``metro`` console script."""

from metro.cli import main

main()

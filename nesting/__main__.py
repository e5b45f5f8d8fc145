"""``python -m nesting``: the same as the ``nesting`` console script."""

from nesting.cli import main

main()

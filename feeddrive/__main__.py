"""``python -m feeddrive``: the same as the ``feeddrive`` console script."""

from feeddrive.cli import main

main()

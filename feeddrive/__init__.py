"""feeddrive: a physically faithful simulator of a laser cutter's X/Y feed drives.

DC servo with analog speed loop, digital P/D/feed-forward position loop, ball screw,
CNC interpolator and G-code programs; predicts following and contour errors. SI units
inside the physics; mm, mm/min and µm at the interfaces.
"""

from metro.clikit import toolkit_version

__version__ = toolkit_version()

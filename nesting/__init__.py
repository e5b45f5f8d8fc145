"""nesting: material utilisation of a carving (nesting) plan, and a price quote.

g = (P - G) / S: P the parts' outer areas, G their holes' areas, S the sheet area;
from a DXF (exact geometry) or an image (OpenCV, with an explicit scale).
"""

from metro.clikit import toolkit_version

__version__ = toolkit_version()

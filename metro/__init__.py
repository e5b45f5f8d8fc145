"""metro: metrology of laser-cut parts from CMM point clouds.

Read point clouds (CSV, IGES), fit reference circles and corners per ISO 12181-2,
diagnose the machine and write reports. Lengths in mm, angles in rad inside the
library; deviations in µm at the edges.
"""

from metro.clikit import toolkit_version

__version__ = toolkit_version()

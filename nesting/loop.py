"""One closed contour in mm, as the readers hand it to the classification."""

from __future__ import annotations

from dataclasses import dataclass

from shapely.geometry import Polygon


@dataclass(frozen=True, kw_only=True, eq=False)
class Loop:
    """One closed contour in mm.

    Parameters
    ----------
    polygon : shapely.geometry.Polygon
        The flattened contour (no interiors).
    area_mm2 : float or None
        True enclosed area when known better than the polygon's (arcs); default polygon area.
    length_mm : float or None
        True contour length; default the polygon's.
    layer : str or None
    where : str
        Location for messages (entity handles).
    """

    polygon: Polygon
    area_mm2: float | None = None
    length_mm: float | None = None
    layer: str | None = None
    where: str = ""

    @property
    def area(self) -> float:
        """Enclosed area (mm^2)."""
        return float(self.polygon.area) if self.area_mm2 is None else float(self.area_mm2)

    @property
    def length(self) -> float:
        """Contour length (mm)."""
        if self.length_mm is None:
            return float(self.polygon.exterior.length)
        return float(self.length_mm)

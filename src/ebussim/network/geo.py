"""UTM projection (WGS84, through ``pyproj``) and the projection of a SUMO network.

SUMO networks built from geo data carry ``projParameter="+proj=utm +zone=Z [+south] ..."`` and a
``netOffset``: net x, y = UTM easting, northing + offset. :class:`Utm` projects with PROJ (the
library SUMO and sumolib's ``convertLonLat2XY`` use) on the very proj string SUMO writes, so our
coordinates are the net's coordinates. The former hand-written series is kept as a test oracle in
:mod:`ebussim.validation.utm_series`; the two agree to nanometres on the shipped networks.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pyproj


def utm_zone(lon_deg: float) -> int:
    """UTM zone number (1-60) of a longitude (no Norway/Svalbard exceptions, like ``--proj.utm``)."""
    return int(np.floor((float(lon_deg) + 180.0) / 6.0) % 60) + 1


@lru_cache(maxsize=None)
def _transformers(proj_parameter: str):
    """(lon/lat -> UTM, UTM -> lon/lat) for one proj string; building one costs ~ms, so it is kept."""
    utm = pyproj.CRS(proj_parameter)
    return (pyproj.Transformer.from_crs("EPSG:4326", utm, always_xy=True),
            pyproj.Transformer.from_crs(utm, "EPSG:4326", always_xy=True))


@dataclass(frozen=True)
class Utm:
    """One UTM zone on WGS84: :meth:`forward` (lon, lat -> easting, northing) and :meth:`inverse`."""

    zone: int
    south: bool = False

    @classmethod
    def for_points(cls, lon_deg, lat_deg) -> "Utm":
        """The zone of the points' centre (what ``netconvert --proj.utm`` picks)."""
        lon = np.asarray(lon_deg, dtype=float)
        lat = np.asarray(lat_deg, dtype=float)
        return cls(utm_zone(0.5 * (np.min(lon) + np.max(lon))), bool(0.5 * (np.min(lat) + np.max(lat)) < 0))

    @property
    def lon0_deg(self) -> float:
        return -183.0 + 6.0 * self.zone

    @property
    def proj_parameter(self) -> str:
        """The proj.4 string SUMO writes for this zone."""
        south = " +south" if self.south else ""
        return f"+proj=utm +zone={self.zone}{south} +ellps=WGS84 +datum=WGS84 +units=m +no_defs"

    def forward(self, lon_deg, lat_deg):
        """Easting, northing [m] of points given in degrees (arrays)."""
        x, y = _transformers(self.proj_parameter)[0].transform(np.asarray(lon_deg, dtype=float), np.asarray(lat_deg, dtype=float))
        return np.asarray(x, dtype=float)[()], np.asarray(y, dtype=float)[()]  # [()]: a scalar for scalar input

    def inverse(self, x, y):
        """Longitude, latitude [deg] of UTM easting, northing [m] (arrays)."""
        lon, lat = _transformers(self.proj_parameter)[1].transform(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        return np.asarray(lon, dtype=float)[()], np.asarray(lat, dtype=float)[()]


@dataclass(frozen=True)
class NetProjection:
    """A SUMO net's geo reference: UTM zone plus ``netOffset`` (net xy = UTM + offset)."""

    utm: Utm
    offset_x: float
    offset_y: float

    def to_xy(self, lon_deg, lat_deg):
        x, y = self.utm.forward(lon_deg, lat_deg)
        return x + self.offset_x, y + self.offset_y

    def to_lonlat(self, x, y):
        return self.utm.inverse(np.asarray(x, dtype=float) - self.offset_x, np.asarray(y, dtype=float) - self.offset_y)

    @classmethod
    def from_net(cls, net) -> "NetProjection":
        """From a ``sumolib`` net (its ``<location>``); raises ValueError when it is not UTM."""
        loc = getattr(net, "_location", {}) or {}
        proj = loc.get("projParameter", "")
        m = re.search(r"\+proj=utm\b.*?\+zone=(\d+)", proj)
        if not m:
            raise ValueError(f"the network's projection {proj!r} is not UTM; build it with netconvert --proj.utm")
        ox, oy = (float(v) for v in loc["netOffset"].split(","))
        return cls(Utm(int(m.group(1)), "+south" in proj), ox, oy)

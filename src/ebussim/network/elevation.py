"""Elevation sources for network nodes: z [m] at (lon, lat).

The network builders give every node (and every edge shape point) a ``z`` from one of these
sources; SUMO then carries 3-D lane shapes, 3-D lane lengths and slopes (libsumo's
``vehicle.getSlope`` is in degrees). Sources:

* :class:`FlatElevation`: z = 0 everywhere, with a warning that the network is flat (the default
  of the builders when no source is given);
* :class:`PointsElevation`: scattered points (CSV ``lat,lon,elevation_m``, a DataFrame or
  arrays), linear on their Delaunay triangulation, the nearest point's height outside their
  convex hull (warned);
* :class:`GeoTiffElevation`: a single-band GeoTIFF DEM in WGS84 degrees or a WGS84 UTM zone,
  bilinear between pixel centres, read by a minimal reader of our own on top of Pillow (neither
  GDAL's Python bindings nor rasterio are dependencies, and neither installs from a wheel
  without a system GDAL). ``netconvert --heightmap.geotiff`` works in SUMO 1.28's PyPI build
  (it has GDAL) and gives the same heights to < 5 cm on a test DEM (tests/test_network_elevation.py),
  but takes rasters in WGS84 degrees only: :func:`~ebussim.network.network_from_osm` hands such
  a file to netconvert (:attr:`GeoTiffElevation.netconvert_args`), everything else is sampled
  with this reader;
* :class:`TrackElevation`: recorded GPS tracks (:class:`~ebussim.gps.GpsTrack` with
  ``elevation_m``): the mean height of the track fixes within ``radius_m``, else the nearest fix
  (warned when it is far). GPS heights are noisy (metres): prefer a DEM or surveyed points.

Every source has ``z(lon_deg, lat_deg) -> ndarray`` (warns about what it had to guess) and
``sample(lon_deg, lat_deg) -> (z, notes)`` (returns the warnings instead, for the builders'
``warnings`` list). Calling a source as ``source(lat_deg, lon_deg)`` (note the order) makes it an
``elevation=`` callable for :func:`ebussim.gps.read_track`.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import ParameterError
from ebussim.geodesy import EARTH_RADIUS_M
from ebussim.userfile import check_readable, read_text

#: Column names accepted for points (the same as :func:`ebussim.gps.read_track`'s CSV).
LAT_COLUMNS = ("lat", "latitude", "lat_deg", "stop_lat", "shape_pt_lat")
LON_COLUMNS = ("lon", "lng", "longitude", "lon_deg", "long", "stop_lon", "shape_pt_lon")
ELEVATION_COLUMNS = ("elevation_m", "elevation", "ele", "altitude", "altitude_m", "alt", "z", "height", "height_m")


FLAT_NOTE = (
    "no elevation source given: the network is flat (every node z = 0, every slope 0 %), so SUMO books no "
    "climbing energy; pass elevation=PointsElevation(csv) / GeoTiffElevation(tif) / TrackElevation(tracks)"
)


def _local_xy(lon_deg, lat_deg, lon0, lat0):
    """Equirectangular metres about (lon0, lat0): good to ~0.1 % over a city."""
    lon = np.asarray(lon_deg, dtype=float)
    lat = np.asarray(lat_deg, dtype=float)
    x = np.radians((lon - lon0 + 180.0) % 360.0 - 180.0) * EARTH_RADIUS_M * math.cos(math.radians(lat0))
    y = np.radians(lat - lat0) * EARTH_RADIUS_M
    return x, y


class ElevationSource:
    """Base class: subclasses implement :meth:`sample`."""

    #: Extra netconvert arguments this source wants (none: the builders write z themselves).
    netconvert_args: tuple = ()

    def sample(self, lon_deg, lat_deg):  # pragma: no cover - abstract
        """``(z, notes)``: heights [m] shaped like the input and a list of warnings."""
        raise NotImplementedError

    def z(self, lon_deg, lat_deg) -> np.ndarray:
        """Heights [m] at the points (arrays of degrees); warns about guesses (outside the data...)."""
        z, notes = self.sample(lon_deg, lat_deg)
        for n in notes:
            warnings.warn(n, stacklevel=2)
        return z

    def __call__(self, lat_deg, lon_deg):
        """``f(lat_deg, lon_deg)`` (lat first), the signature :func:`ebussim.gps.read_track` takes."""
        return self.z(lon_deg, lat_deg)

    @property
    def is_flat(self) -> bool:
        return False



def elevation_or_flat(elevation) -> "ElevationSource":
    """The builders' elevation argument: None -> :class:`FlatElevation`; anything else must be a source."""
    if elevation is None:
        return FlatElevation()
    if not isinstance(elevation, ElevationSource):
        raise ParameterError(
            f"elevation={elevation!r}: give an ebussim.network.elevation source (PointsElevation, GeoTiffElevation...)"
        )
    return elevation

class FlatElevation(ElevationSource):
    """z = 0 everywhere; every :meth:`sample` notes that the network is flat."""

    description = "flat (z = 0)"

    def sample(self, lon_deg, lat_deg):
        return np.zeros(np.shape(lon_deg)), [FLAT_NOTE]

    @property
    def is_flat(self) -> bool:
        return True

    def __repr__(self):
        return "FlatElevation()"


def _find(columns, aliases, what, label):
    low = {str(c).strip().lower(): c for c in columns}
    for a in aliases:
        if a in low:
            return low[a]
    raise ParameterError(
        f"{label}: no {what} column (columns: {list(columns)}); name it one of {', '.join(aliases)}"
    )


def _read_points_csv(path: Path) -> pd.DataFrame:
    """A points CSV as a table (``,``, ``;`` or tab separated); a typed error for anything unreadable."""
    import csv
    import io

    hint = "give a CSV with lat, lon, elevation_m"
    text = read_text(path, "elevation points file", ParameterError, hint)
    if not text.strip():
        raise ParameterError(f"{path}: empty file; {hint} (a header and at least 3 rows)")
    try:
        return pd.read_csv(io.StringIO(text), sep=None, engine="python")
    except (csv.Error, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
        raise ParameterError(f"{path}: not a readable CSV ({e}); {hint}, one point per row") from None


class PointsElevation(ElevationSource):
    """Scattered elevation points: linear on their Delaunay triangulation, nearest outside.

    Parameters
    ----------
    points : str or Path (CSV with a header), pandas.DataFrame, or a tuple ``(lat, lon, elevation_m)``
        Columns ``lat``/``latitude``, ``lon``/``lng``/``longitude``, ``elevation_m``/``elevation``/
        ``ele``/``altitude``/``z``; at least 3 points not on one line.
    """

    def __init__(self, points):
        from scipy.interpolate import LinearNDInterpolator
        from scipy.spatial import QhullError, cKDTree

        if isinstance(points, (str, Path)):
            path = Path(points)
            df = _read_points_csv(path)
            label = str(path)
        elif isinstance(points, pd.DataFrame):
            df, label = points, "elevation points"
        else:
            try:
                lat, lon, ele = points
            except (TypeError, ValueError):
                raise ParameterError(
                    f"points={type(points).__name__}: give a CSV path, a DataFrame or (lat, lon, elevation_m) arrays"
                ) from None
            df, label = pd.DataFrame({"lat": lat, "lon": lon, "elevation_m": ele}), "elevation points"
        cols = [_find(df.columns, a, w, label) for a, w in (
            (LAT_COLUMNS, "latitude"), (LON_COLUMNS, "longitude"), (ELEVATION_COLUMNS, "elevation"))]
        vals = df[cols].apply(pd.to_numeric, errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(vals).all(axis=1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ParameterError(f"{label}: row {i + 1} ({df.iloc[i].to_dict()}) is not numeric; every point needs lat, lon, elevation_m")
        lat, lon, ele = vals.T
        if np.any(np.abs(lat) > 90) or np.any(np.abs(lon) > 180):
            raise ParameterError(f"{label}: latitude/longitude out of range; give WGS84 degrees")
        if len(lat) < 3:
            raise ParameterError(f"{label}: {len(lat)} elevation points; interpolation needs at least 3 not on one line")
        self.label = label
        self.lat0, self.lon0 = float(np.mean(lat)), float(np.mean(lon))
        xy = np.column_stack(_local_xy(lon, lat, self.lon0, self.lat0))
        try:
            self._linear = LinearNDInterpolator(xy, ele)
        except QhullError:
            raise ParameterError(f"{label}: the elevation points lie on one line; they must span the network's area") from None
        self._tree = cKDTree(xy)
        self._ele = ele
        self.n_points = len(ele)
        self.description = f"{len(ele)} points ({label})"

    def sample(self, lon_deg, lat_deg):
        shape = np.shape(lon_deg)
        q = np.column_stack([a.ravel() for a in _local_xy(lon_deg, lat_deg, self.lon0, self.lat0)])
        z = np.asarray(self._linear(q), dtype=float).ravel()
        notes = []
        outside = ~np.isfinite(z)
        if outside.any():
            d, i = self._tree.query(q[outside])
            z[outside] = self._ele[i]
            notes.append(
                f"{self.label}: {int(outside.sum())} of {len(z)} points lie outside the convex hull of the "
                f"{self.n_points} elevation points; used the nearest point's elevation (up to {float(d.max()):.0f} m away)"
            )
        return z.reshape(shape), notes

    def __repr__(self):
        return f"PointsElevation({self.description})"


class TrackElevation(ElevationSource):
    """Heights recorded along GPS tracks: mean of the fixes within ``radius_m``, else the nearest fix.

    Parameters
    ----------
    tracks : GpsTrack or list of GpsTrack
        Tracks with ``elevation_m`` (those without are skipped; at least one needs it).
    radius_m : float
        Fixes within this distance of a point are averaged (damps GPS height noise).
    far_m : float
        A point farther than this from every fix is noted (its height is a guess).
    """

    def __init__(self, tracks, *, radius_m: float = 25.0, far_m: float = 100.0):
        from scipy.spatial import cKDTree

        if not radius_m > 0 or not far_m > 0:
            raise ParameterError(f"radius_m={radius_m!r}, far_m={far_m!r}: both must be > 0 m")
        if not isinstance(tracks, (list, tuple)):
            tracks = [tracks]
        lat, lon, ele = [], [], []
        for t in tracks:
            if getattr(t, "elevation_m", None) is None:
                continue
            keep = np.isfinite(t.elevation_m)
            lat.append(np.asarray(t.lat_deg)[keep])
            lon.append(np.asarray(t.lon_deg)[keep])
            ele.append(np.asarray(t.elevation_m)[keep])
        if not lat or sum(len(a) for a in lat) == 0:
            raise ParameterError(
                f"none of the {len(tracks)} GPS track(s) has elevations; record tracks with <ele>/elevation, "
                "or use PointsElevation / GeoTiffElevation"
            )
        lat, lon, self._ele = np.concatenate(lat), np.concatenate(lon), np.concatenate(ele)
        self.lat0, self.lon0 = float(np.mean(lat)), float(np.mean(lon))
        self._tree = cKDTree(np.column_stack(_local_xy(lon, lat, self.lon0, self.lat0)))
        self.radius_m, self.far_m = float(radius_m), float(far_m)
        self.description = f"{len(self._ele)} fixes of {len(tracks)} GPS track(s)"

    def sample(self, lon_deg, lat_deg):
        shape = np.shape(lon_deg)
        q = np.column_stack([a.ravel() for a in _local_xy(lon_deg, lat_deg, self.lon0, self.lat0)])
        d, i = self._tree.query(q)
        z = self._ele[i].astype(float)
        for k, near in enumerate(self._tree.query_ball_point(q, self.radius_m)):
            if len(near) > 1:
                z[k] = float(np.mean(self._ele[near]))
        notes = []
        far = d > self.far_m
        if far.any():
            notes.append(
                f"GPS tracks: {int(far.sum())} of {len(z)} points are more than {self.far_m:.0f} m from every track fix "
                f"(up to {float(d.max()):.0f} m); their elevation is the nearest fix's"
            )
        return z.reshape(shape), notes

    def __repr__(self):
        return f"TrackElevation({self.description})"


# --- GeoTIFF -----------------------------------------------------------------------------------

_TAG_PIXEL_SCALE = 33550
_TAG_TIEPOINT = 33922
_TAG_TRANSFORM = 34264
_TAG_GEOKEYS = 34735
_TAG_NODATA = 42113
_KEY_MODEL_TYPE = 1024  # 1 projected, 2 geographic
_KEY_RASTER_TYPE = 1025  # 1 pixel is area, 2 pixel is point
_KEY_GEOGRAPHIC = 2048
_KEY_PROJECTED = 3072


def _geokeys(raw) -> dict:
    raw = [int(v) for v in raw]
    n = raw[3]
    out = {}
    for k in range(n):
        key, loc, _count, value = raw[4 + 4 * k: 8 + 4 * k]
        if loc == 0:  # short value stored inline; others (doubles, ASCII) are not needed here
            out[key] = value
    return out


class GeoTiffElevation(ElevationSource):
    """A single-band GeoTIFF DEM (WGS84 degrees or a WGS84 UTM zone), bilinear between pixel centres.

    Read with Pillow (any sample type Pillow opens as one band: float32, int16, uint16...);
    ``nodata`` pixels and points outside the raster take the nearest valid pixel (noted).
    """

    def __init__(self, path):
        from PIL import Image

        self.path = check_readable(path, "GeoTIFF", ParameterError, "give a single-band GeoTIFF DEM")
        try:
            with Image.open(self.path) as im:
                tags = dict(im.tag_v2)
                band = np.array(im, dtype=float)
        except Exception as e:  # Pillow raises many kinds for unreadable TIFFs
            raise ParameterError(
                f"{self.path}: cannot read as a single-band TIFF ({e}); convert it to an uncompressed or "
                "deflate float32 GeoTIFF in WGS84 (gdal_translate / gdalwarp -t_srs EPSG:4326)"
            ) from e
        if band.ndim != 2:
            raise ParameterError(f"{self.path}: {band.ndim}-D raster; give a single-band DEM")
        keys = _geokeys(tags[_TAG_GEOKEYS]) if _TAG_GEOKEYS in tags else {}
        if _TAG_TRANSFORM in tags:
            m = [float(v) for v in tags[_TAG_TRANSFORM]]
            if abs(m[1]) > 0 or abs(m[4]) > 0:
                raise ParameterError(f"{self.path}: rotated rasters are not supported; warp it north-up first")
            sx, x0, sy, y0 = m[0], m[3], m[5], m[7]
        elif _TAG_PIXEL_SCALE in tags and _TAG_TIEPOINT in tags:
            scale = [float(v) for v in tags[_TAG_PIXEL_SCALE]]
            tie = [float(v) for v in tags[_TAG_TIEPOINT]]
            sx, sy = scale[0], -scale[1]
            x0, y0 = tie[3] - tie[0] * sx, tie[4] - tie[1] * sy
        else:
            raise ParameterError(f"{self.path}: no GeoTIFF georeference (ModelPixelScale + ModelTiepoint tags); not a GeoTIFF DEM")
        if keys.get(_KEY_RASTER_TYPE, 1) == 1:  # pixel is area: the tie point is a pixel corner
            x0, y0 = x0 + 0.5 * sx, y0 + 0.5 * sy
        model = keys.get(_KEY_MODEL_TYPE, 2)
        self.utm = None
        if model == 1:
            from ebussim.network.geo import Utm

            code = keys.get(_KEY_PROJECTED)
            if code is None or not (32601 <= code <= 32660 or 32701 <= code <= 32760):
                raise ParameterError(
                    f"{self.path}: projected CRS EPSG:{code} is not supported; use WGS84 degrees (EPSG:4326) "
                    "or WGS84 / UTM (EPSG:326xx/327xx): gdalwarp -t_srs EPSG:4326"
                )
            self.utm = Utm(code % 100, code >= 32701)
        elif model == 2:
            code = keys.get(_KEY_GEOGRAPHIC, 4326)
            if code not in (4326, 4269, 4258, 32767):
                raise ParameterError(f"{self.path}: geographic CRS EPSG:{code} is not supported; use WGS84 (EPSG:4326)")
        else:
            raise ParameterError(f"{self.path}: GeoTIFF model type {model} is not supported (geographic or projected only)")
        nodata = tags.get(_TAG_NODATA)
        if nodata is not None:
            try:
                band[band == float(str(nodata).strip("\x00 "))] = np.nan
            except ValueError:
                pass
        self._band = band
        self._x0, self._y0, self._sx, self._sy = x0, y0, sx, sy
        self.shape = band.shape
        self.description = f"GeoTIFF {self.path.name} ({band.shape[1]} x {band.shape[0]} pixels)"
        # netconvert looks pixels up by lon/lat: only a raster in degrees can go to it directly
        self.netconvert_args = ("--heightmap.geotiff", str(self.path.resolve())) if self.utm is None else ()
        if np.isnan(band).any():
            from scipy.ndimage import distance_transform_edt

            idx = distance_transform_edt(np.isnan(band), return_distances=False, return_indices=True)
            self._filled = band[tuple(idx)]
        else:
            self._filled = band

    def sample(self, lon_deg, lat_deg):
        shape = np.shape(lon_deg)
        lon = np.asarray(lon_deg, dtype=float).ravel()
        lat = np.asarray(lat_deg, dtype=float).ravel()
        x, y = (lon, lat) if self.utm is None else self.utm.forward(lon, lat)
        col = (x - self._x0) / self._sx
        row = (y - self._y0) / self._sy
        ny, nx = self._band.shape
        notes = []
        outside = (col < -0.5) | (col > nx - 0.5) | (row < -0.5) | (row > ny - 0.5)
        if outside.any():
            notes.append(
                f"{self.path.name}: {int(outside.sum())} of {len(lon)} points lie outside the DEM; "
                "used the nearest edge pixel's elevation"
            )
        col = np.clip(col, 0.0, nx - 1.0)
        row = np.clip(row, 0.0, ny - 1.0)
        c0 = np.minimum(np.floor(col).astype(int), max(nx - 2, 0))
        r0 = np.minimum(np.floor(row).astype(int), max(ny - 2, 0))
        c1, r1 = np.minimum(c0 + 1, nx - 1), np.minimum(r0 + 1, ny - 1)
        fc, fr = col - c0, row - r0
        b = self._filled
        z = ((1 - fr) * ((1 - fc) * b[r0, c0] + fc * b[r0, c1]) + fr * ((1 - fc) * b[r1, c0] + fc * b[r1, c1]))
        nodata = np.isnan(self._band[r0, c0]) | np.isnan(self._band[r1, c1])
        if nodata.any():
            notes.append(f"{self.path.name}: {int(nodata.sum())} of {len(lon)} points fall on nodata pixels; filled from the nearest valid pixel")
        return z.reshape(shape), notes

    def __repr__(self):
        return f"GeoTiffElevation({str(self.path)!r})"


def write_geotiff(path, elevation_m, *, lon_min: float, lat_max: float, dlon_deg: float, dlat_deg: float) -> Path:
    """Write a float32 GeoTIFF DEM in WGS84 degrees (north-up, pixel-is-area).

    ``elevation_m[row, col]``: row 0 is the northern edge (``lat_max``), col 0 the western
    (``lon_min``); pixels are ``dlon_deg`` x ``dlat_deg``. Readable by :class:`GeoTiffElevation`
    and by GDAL (``netconvert --heightmap.geotiff``). For tests and for turning surveyed points
    into a DEM.
    """
    from PIL import Image, TiffImagePlugin, TiffTags

    arr = np.asarray(elevation_m, dtype=np.float32)
    if arr.ndim != 2:
        raise ParameterError(f"elevation_m has shape {arr.shape}; give a 2-D grid (rows north to south)")
    ifd = TiffImagePlugin.ImageFileDirectory_v2()
    ifd[_TAG_PIXEL_SCALE] = (float(dlon_deg), float(dlat_deg), 0.0)
    ifd.tagtype[_TAG_PIXEL_SCALE] = TiffTags.DOUBLE
    ifd[_TAG_TIEPOINT] = (0.0, 0.0, 0.0, float(lon_min), float(lat_max), 0.0)
    ifd.tagtype[_TAG_TIEPOINT] = TiffTags.DOUBLE
    # GeoKey directory: version 1.1.0, 4 keys: geographic model, pixel is area, WGS84, angular unit degree.
    ifd[_TAG_GEOKEYS] = (1, 1, 0, 4, 1024, 0, 1, 2, 1025, 0, 1, 1, 2048, 0, 1, 4326, 2054, 0, 1, 9102)
    ifd.tagtype[_TAG_GEOKEYS] = TiffTags.SHORT
    path = Path(path)
    Image.fromarray(arr).save(path, tiffinfo=ifd)
    return path

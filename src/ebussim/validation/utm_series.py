"""The hand-written UTM projection (Krueger's series to order n^6, Karney 2011), kept as a test oracle.

ebussim projects with ``pyproj`` (:class:`ebussim.network.geo.Utm`); this independent,
equation-shaped twin is what the projection's reference test compares it with (they agree to
nanometres within a zone). It is never on the production path.

References: C. F. F. Karney, "Transverse Mercator with an accuracy of a few nanometers",
J. Geodesy 85 (2011) 475-485, eqs. (7)-(11), (35)-(36).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_A = 6378137.0
_F = 1.0 / 298.257223563
_N = _F / (2.0 - _F)
_E = np.sqrt(_F * (2.0 - _F))
_K0 = 0.9996
_FE = 500_000.0
_FN_SOUTH = 10_000_000.0
_n = _N
_AA = _A / (1.0 + _n) * (1.0 + _n**2 / 4.0 + _n**4 / 64.0 + _n**6 / 256.0)
_ALPHA = np.array([
    _n / 2 - 2 * _n**2 / 3 + 5 * _n**3 / 16 + 41 * _n**4 / 180 - 127 * _n**5 / 288 + 7891 * _n**6 / 37800,
    13 * _n**2 / 48 - 3 * _n**3 / 5 + 557 * _n**4 / 1440 + 281 * _n**5 / 630 - 1983433 * _n**6 / 1935360,
    61 * _n**3 / 240 - 103 * _n**4 / 140 + 15061 * _n**5 / 26880 + 167603 * _n**6 / 181440,
    49561 * _n**4 / 161280 - 179 * _n**5 / 168 + 6601661 * _n**6 / 7257600,
    34729 * _n**5 / 80640 - 3418889 * _n**6 / 1995840,
    212378941 * _n**6 / 319334400,
])
_BETA = np.array([
    _n / 2 - 2 * _n**2 / 3 + 37 * _n**3 / 96 - _n**4 / 360 - 81 * _n**5 / 512 + 96199 * _n**6 / 604800,
    _n**2 / 48 + _n**3 / 15 - 437 * _n**4 / 1440 + 46 * _n**5 / 105 - 1118711 * _n**6 / 3870720,
    17 * _n**3 / 480 - 37 * _n**4 / 840 - 209 * _n**5 / 4480 + 5569 * _n**6 / 90720,
    4397 * _n**4 / 161280 - 11 * _n**5 / 504 - 830251 * _n**6 / 7257600,
    4583 * _n**5 / 161280 - 108847 * _n**6 / 3991680,
    20648693 * _n**6 / 638668800,
])
_J2 = 2.0 * np.arange(1, 7)


@dataclass(frozen=True)
class KruegerUtm:
    """One UTM zone on WGS84 by the series: :meth:`forward` (lon, lat -> easting, northing) and :meth:`inverse`."""

    zone: int
    south: bool = False

    @property
    def lon0_deg(self) -> float:
        return -183.0 + 6.0 * self.zone

    def forward(self, lon_deg, lat_deg):
        """Easting, northing [m] of points given in degrees (arrays)."""
        lam = np.radians((np.asarray(lon_deg, dtype=float) - self.lon0_deg + 180.0) % 360.0 - 180.0)
        phi = np.radians(np.asarray(lat_deg, dtype=float))
        s = np.sin(phi)
        t = np.sinh(np.arctanh(s) - _E * np.arctanh(_E * s))
        xi_p = np.arctan2(t, np.cos(lam))
        eta_p = np.arctanh(np.sin(lam) / np.sqrt(1.0 + t * t))
        a = xi_p[..., None] * _J2
        b = eta_p[..., None] * _J2
        xi = xi_p + np.sum(_ALPHA * np.sin(a) * np.cosh(b), axis=-1)
        eta = eta_p + np.sum(_ALPHA * np.cos(a) * np.sinh(b), axis=-1)
        x = _FE + _K0 * _AA * eta
        y = _K0 * _AA * xi + (_FN_SOUTH if self.south else 0.0)
        return x, y

    def inverse(self, x, y):
        """Longitude, latitude [deg] of UTM easting, northing [m] (arrays)."""
        xi = (np.asarray(y, dtype=float) - (_FN_SOUTH if self.south else 0.0)) / (_K0 * _AA)
        eta = (np.asarray(x, dtype=float) - _FE) / (_K0 * _AA)
        a = xi[..., None] * _J2
        b = eta[..., None] * _J2
        xi_p = xi - np.sum(_BETA * np.sin(a) * np.cosh(b), axis=-1)
        eta_p = eta - np.sum(_BETA * np.cos(a) * np.sinh(b), axis=-1)
        tau_p = np.sin(xi_p) / np.sqrt(np.sinh(eta_p) ** 2 + np.cos(xi_p) ** 2)
        lam = np.arctan2(np.sinh(eta_p), np.cos(xi_p))
        tau = tau_p.copy()
        for _ in range(5):  # Newton on tau' = tau sqrt(1 + sigma^2) - sigma sqrt(1 + tau^2)
            sigma = np.sinh(_E * np.arctanh(_E * tau / np.sqrt(1.0 + tau * tau)))
            tau_i = tau * np.sqrt(1.0 + sigma * sigma) - sigma * np.sqrt(1.0 + tau * tau)
            df = ((1.0 - _E * _E) * np.sqrt(1.0 + tau_i * tau_i) * np.sqrt(1.0 + tau * tau)
                  / (1.0 + (1.0 - _E * _E) * tau * tau))
            f = tau_i - tau_p
            tau = tau - f / df
        return self.lon0_deg + np.degrees(lam), np.degrees(np.arctan(tau))

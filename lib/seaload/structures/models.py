"""Parametric models of paper B's MSV, Simon Stevin and SWATH and paper C's GVA 4000.

Each structure is built once from :data:`seaload.structures.data.STRUCTURE_DATA`
and gives every method the same geometry and mass:

* :meth:`body` -- a Capytaine FloatingBody (:func:`seaload.bem3d.semi_submersible`
  or :func:`seaload.bem3d.swath`), with mass and centre of gravity;
* :meth:`morison_elements` -- :mod:`seaload.morison` elements (pontoons,
  columns, bracings, hulls, struts); :meth:`column_elements` the columns
  (struts) alone, which strip theory leaves to Morison (paper B, §3.1);
* :meth:`strip_hull` -- a :class:`seaload.strip.hull.StripHull` of the twin
  pontoon (hull) sections;
* :meth:`mass_model`, :meth:`mass_distribution` -- mass = rho x the geometric
  displacement (free floating in equilibrium), KG and radii of gyration of the
  table, and a port/starboard mass distribution for sectional loads;
* :meth:`hydrostatic_stiffness` -- closed-form hydrostatics of the geometry
  (columns' or pontoons' waterplane).

Axes: Capytaine's (x forward, y to port, z up, z = 0 the waterline), origin
at the waterplane centre; the keel is at z = -draft.
"""

import logging
from dataclasses import dataclass

import numpy as np

from ..bem3d import semi_submersible, swath
from ..constants import DEFAULTS
from ..morison import cylinder, pontoon
from ..motions import MassDistribution, MassModel, SegmentMass, hydrostatic_stiffness
from ..sections.geometry import Hull, Section, multi_hull, rectangle, submerged_circle, submerged_rectangle
from ..strip.hull import Strip, StripHull, prismatic
from .data import STRUCTURE_DATA, derived_value

LOG = logging.getLogger(__name__)

__all__ = ["Structure", "SemiSubmersible", "Swath", "structure", "STRUCTURES"]

STRUCTURES = tuple(STRUCTURE_DATA)

#: Freeboard of the meshed/Morison columns and struts above the waterline, m (only the wetted part matters).
_ABOVE = 2.0


def _radii_at_g(kxx, kyy, kzz, kg_over_keel, draft, about):
    """Radii about G (m), from radii about G or about the waterline point (parallel-axis theorem)."""
    if about == "waterline":
        return MassModel(1.0, (0.0, 0.0, kg_over_keel - draft), (kxx, kyy, kzz), radii_about=(0.0, 0.0, 0.0)).radii_at_cog()
    return np.array([kxx, kyy, kzz])


@dataclass
class Structure:
    """Common part of the structure models: mass model, mass distribution, headings (see module doc)."""

    name: str
    data: dict
    rho: float = DEFAULTS["rho"]
    g: float = DEFAULTS["g"]

    def value(self, key):
        """A value of the structure's data table entry."""
        return derived_value(self.data, key)

    @property
    def paper(self):
        return self.data["paper"]

    @property
    def draft(self):
        return float(self.value("draft"))

    @property
    def reference_length(self):
        """The L of the papers' lambda/L axes, m."""
        return float(self.value("reference_length"))

    @property
    def center_of_gravity(self):
        """(0, 0, KG - draft), m."""
        return (0.0, 0.0, float(self.value("kg")) - self.draft)

    def load_moment_point(self):
        """Moment point of the centreline loads, m: paper C's deck level (37 m above base) on the
        vertical through G for GVA 4000, the waterline origin (paper B) otherwise."""
        if "moment_height" in self.data:
            return (0.0, 0.0, float(self.value("moment_height")) - self.draft)
        return (0.0, 0.0, 0.0)

    def radii_of_gyration(self):
        """(k_xx, k_yy, k_zz) about G, m (yaw from the identity of :mod:`.data` when not tabulated)."""
        about = derived_value(self.data, "radii_about") if "radii_about" in self.data else "cog"
        kxx, kyy = float(self.value("roll_radius")), float(self.value("pitch_radius"))
        kzz = self.value("yaw_radius")
        if kzz is None:
            s_z = float(self.value("kg")) / 2.0
            kzz = np.sqrt(kxx**2 + kyy**2 - 2 * s_z**2)
        return tuple(float(v) for v in _radii_at_g(kxx, kyy, float(kzz), float(self.value("kg")), self.draft, about))

    def mass_model(self):
        """:class:`seaload.motions.MassModel`: mass rho V (kg), G, radii about G."""
        return MassModel(mass=self.rho * self.displaced_volume(), center_of_gravity=self.center_of_gravity,
                         radii_of_gyration=self.radii_of_gyration())

    def mass_distribution(self):
        """Port and starboard line masses reproducing the mass model exactly (mass, G, radii).

        Two equal :class:`~seaload.motions.SegmentMass` at y = +-Y, z = z_G, length l,
        section radii (s_y, s_z), from k_xx^2 = q + s_z^2, k_yy^2 = l^2/12 + s_z^2,
        k_zz^2 = l^2/12 + q with q = Y^2 + s_y^2; Y is the pontoon (hull)
        half-spacing when q allows it (else Y = sqrt(q), s_y = 0).
        """
        kxx, kyy, kzz = self.radii_of_gyration()
        q = (kxx**2 + kzz**2 - kyy**2) / 2
        sz2 = (kxx**2 + kyy**2 - kzz**2) / 2
        l2 = 6.0 * (kyy**2 + kzz**2 - kxx**2)
        if min(q, sz2, l2) <= 0:
            raise ValueError(f"{self.name}: radii {kxx:.4g}, {kyy:.4g}, {kzz:.4g} m violate the triangle "
                             "inequalities of an inertia tensor")
        y = min(self.half_spacing, np.sqrt(q))
        sy = np.sqrt(max(q - y * y, 0.0))
        mm = self.mass_model()
        zg = mm.center_of_gravity[2]
        half = np.sqrt(l2) / 2
        return MassDistribution([SegmentMass(-half, half, mm.mass / 2, y=s * y, z=zg, section_radii=(sy, np.sqrt(sz2)))
                                 for s in (-1.0, 1.0)], mass_model=mm)

    def morison_elements(self):
        """All Morison elements of the structure."""
        return self.hull_elements() + self.column_elements() + self.bracing_elements()

    def bracing_elements(self):
        return []

    def hydrostatic_stiffness(self, rotation_center=(0.0, 0.0, 0.0)):
        """Closed-form hydrostatic stiffness (6x6 DataArray) from the geometry's waterplane, volume and G."""
        area, centre, inertia = self.waterplane()
        mm = self.mass_model()
        return hydrostatic_stiffness(waterplane_area=area, waterplane_center=centre, waterplane_inertia=inertia,
                                     displaced_volume=self.displaced_volume(),
                                     center_of_buoyancy=self.center_of_buoyancy(), mass=mm.mass,
                                     center_of_gravity=mm.center_of_gravity, rotation_center=rotation_center,
                                     rho=self.rho, g=self.g)


def _rect_waterplane(pieces):
    """Sum of rectangles (x_c, y_c, length along x, width along y): area, centre, moments about the origin."""
    a = sum(l * w for _, _, l, w in pieces)
    if a == 0:
        return 0.0, (0.0, 0.0), (0.0, 0.0, 0.0)
    sx = sum(l * w * x for x, _, l, w in pieces)
    sy = sum(l * w * y for _, y, l, w in pieces)
    ixx = sum(l * w**3 / 12 + l * w * y * y for _, y, l, w in pieces)
    iyy = sum(w * l**3 / 12 + l * w * x * x for x, _, l, w in pieces)
    ixy = sum(l * w * x * y for x, y, l, w in pieces)
    return a, (sx / a, sy / a), (ixx, iyy, ixy)


@dataclass
class SemiSubmersible(Structure):
    """Twin box pontoons with vertical circular columns and horizontal bracings (MSV, Simon Stevin, GVA 4000)."""

    @property
    def pontoon_length(self):
        return float(self.value("pontoon_length"))

    @property
    def pontoon_beam(self):
        return float(self.value("pontoon_beam"))

    @property
    def pontoon_height(self):
        return float(self.value("pontoon_height"))

    @property
    def pontoon_spacing(self):
        return float(self.value("pontoon_spacing"))

    @property
    def half_spacing(self):
        return self.pontoon_spacing / 2

    @property
    def columns(self):
        return tuple(tuple(float(v) for v in c) for c in self.value("columns"))

    @property
    def bracings(self):
        return tuple((tuple(p1), tuple(p2), float(d)) for p1, p2, d in self.value("bracings"))

    @property
    def pontoons_submerged(self):
        """True at operational/survival draught (pontoon tops below z = 0)."""
        return self.draft > self.pontoon_height

    def _wet_bracings(self):
        out = []
        for p1, p2, d in self.bracings:
            ztop = max(p1[2], p2[2]) + d / 2
            zbot = min(p1[2], p2[2]) - d / 2
            if zbot >= 0:
                continue
            if ztop > 0:
                raise ValueError(f"{self.name}: bracing {p1}-{p2} cuts the free surface (not supported)")
            out.append((np.asarray(p1, float), np.asarray(p2, float), d))
        return out

    # --- geometry ---------------------------------------------------------------------------
    def _volumes(self):
        """(volume m^3, centroid (3,)) of each wetted part: pontoons, columns, bracings."""
        parts = []
        hp = min(self.pontoon_height, self.draft)
        for y in (-self.half_spacing, self.half_spacing):
            parts.append((self.pontoon_length * self.pontoon_beam * hp, np.array([0.0, y, -self.draft + hp / 2])))
        wet = self.draft - self.pontoon_height
        if wet > 0:
            for x, y, d in self.columns:
                parts.append((np.pi * d * d / 4 * wet, np.array([x, y, -wet / 2])))
        for p1, p2, d in self._wet_bracings():
            parts.append((np.pi * d * d / 4 * np.linalg.norm(p2 - p1), (p1 + p2) / 2))
        return parts

    def displaced_volume(self):
        """Geometric displacement V, m^3 (box pontoons + wetted columns + wetted bracings)."""
        return float(sum(v for v, _ in self._volumes()))

    def center_of_buoyancy(self):
        """(x_B, y_B, z_B), m."""
        parts = self._volumes()
        return sum(v * c for v, c in parts) / sum(v for v, _ in parts)

    def waterplane(self):
        """Waterplane of the columns (pontoons submerged) or of the pontoons (transit): A, centre, moments."""
        if self.pontoons_submerged:
            a = sum(np.pi * d * d / 4 for _, _, d in self.columns)
            if a == 0:
                return 0.0, (0.0, 0.0), (0.0, 0.0, 0.0)
            ixx = sum(np.pi * d**4 / 64 + np.pi * d * d / 4 * y * y for _, y, d in self.columns)
            iyy = sum(np.pi * d**4 / 64 + np.pi * d * d / 4 * x * x for x, _, d in self.columns)
            ixy = sum(np.pi * d * d / 4 * x * y for x, y, d in self.columns)
            cx = sum(np.pi * d * d / 4 * x for x, _, d in self.columns) / a
            cy = sum(np.pi * d * d / 4 * y for _, y, d in self.columns) / a
            return a, (cx, cy), (ixx, iyy, ixy)
        return _rect_waterplane([(0.0, y, self.pontoon_length, self.pontoon_beam)
                                 for y in (-self.half_spacing, self.half_spacing)])

    def metacentric_heights(self):
        """(GM_T, GM_L), m, of the geometry (KB + I / V - KG)."""
        _, _, (ixx, iyy, _) = self.waterplane()
        v, zb, zg = self.displaced_volume(), self.center_of_buoyancy()[2], self.center_of_gravity[2]
        return ixx / v + zb - zg, iyy / v + zb - zg

    # --- methods' models -------------------------------------------------------------------
    def body(self, panel_size=None, *, omega_max=None, panels_per_wavelength=8.0, lid=True, water_depth=np.inf,
             rotation_center=(0.0, 0.0, 0.0)):
        """Capytaine FloatingBody (:func:`seaload.bem3d.semi_submersible`), mass and G set."""
        mm = self.mass_model()
        return semi_submersible(self.pontoon_length, self.pontoon_beam, self.pontoon_height, self.pontoon_spacing,
                                self.draft, columns=self.columns, panel_size=panel_size, omega_max=omega_max,
                                panels_per_wavelength=panels_per_wavelength,
                                bracings=[(tuple(p1), tuple(p2), d) for p1, p2, d in self._wet_bracings()] or None,
                                lid=lid, rotation_center=rotation_center, water_depth=water_depth,
                                center_of_mass=mm.center_of_gravity, mass=mm.mass)

    def hull_elements(self):
        """The two pontoons as rectangular Morison elements (ends exposed)."""
        zc = -self.draft + self.pontoon_height / 2
        return [pontoon((-self.pontoon_length / 2, y, zc), (self.pontoon_length / 2, y, zc), self.pontoon_beam,
                        self.pontoon_height, name=f"pontoon y={y:+g}")
                for y in (-self.half_spacing, self.half_spacing)]

    def column_elements(self):
        """Vertical columns standing on the pontoon decks ('junction' bottoms); [] when they are dry."""
        if not self.pontoons_submerged:
            return []
        z0 = -self.draft + self.pontoon_height
        return [cylinder((x, y, z0), (x, y, _ABOVE), d, ends=("junction", "none"), name=f"column ({x:+g}, {y:+g})")
                for x, y, d in self.columns]

    def bracing_elements(self):
        """Wetted bracings; their ends cover patches of the column walls ('junction': the end pressure
        cancels the covered patch that the column's Morison force counts, paper B §2.4.1)."""
        return [cylinder(p1, p2, d, ends=("junction", "junction"), name="bracing")
                for p1, p2, d in self._wet_bracings()]

    def section(self, *, n_panels=40, panel_size=None):
        """The twin-pontoon 2D section (multi_hull of rectangles, submerged at operational draught)."""
        b, h = self.pontoon_beam, self.pontoon_height
        if self.pontoons_submerged:
            one = submerged_rectangle(b, h, self.draft - h, n_panels=n_panels, panel_size=panel_size)
        else:
            one = rectangle(b, self.draft, freeboard=h - self.draft, n_panels=n_panels, panel_size=panel_size)
        return multi_hull(one, (-self.half_spacing, self.half_spacing), name=f"{self.name} pontoons")

    def strip_hull(self, n_stations=20, *, n_panels=40, panel_size=None):
        """StripHull of the pontoons (columns and bracings are left to :meth:`column_elements` / Morison)."""
        return prismatic(self.section(n_panels=n_panels, panel_size=panel_size), self.pontoon_length, n_stations,
                         submerged=self.pontoons_submerged, name=self.name)


@dataclass
class Swath(Structure):
    """Two submerged circular hulls, each with one surface-piercing strut (paper B's SWATH)."""

    @property
    def hull_length(self):
        return float(self.value("hull_length"))

    @property
    def hull_diameter(self):
        return float(self.value("hull_diameter"))

    @property
    def hull_spacing(self):
        return float(self.value("hull_spacing"))

    @property
    def half_spacing(self):
        return self.hull_spacing / 2

    @property
    def strut_length(self):
        return float(self.value("strut_length"))

    @property
    def strut_thickness(self):
        return float(self.value("strut_thickness"))

    @property
    def hull_axis_z(self):
        return -self.draft + self.hull_diameter / 2

    @property
    def strut_bottom_z(self):
        """Height where the strut walls meet the hull, m."""
        r, t = self.hull_diameter / 2, self.strut_thickness
        return self.hull_axis_z + np.sqrt(r * r - t * t / 4)

    def _segment(self):
        """Area (m^2) and centroid height (m) of the circular segment above the strut's chord (inside the strut)."""
        r = self.hull_diameter / 2
        phs = np.arcsin(self.strut_thickness / self.hull_diameter)
        area = r * r * (2 * phs - np.sin(2 * phs)) / 2
        return area, self.hull_axis_z + 4 * r * np.sin(phs) ** 3 / (3 * (2 * phs - np.sin(2 * phs)))

    def _volumes(self):
        """(volume, centroid height) of each hull: the circle, the strut from the chord up, minus their overlap."""
        r = self.hull_diameter / 2
        seg, z_seg = self._segment()
        zb = self.strut_bottom_z
        return [(np.pi * r * r * self.hull_length, self.hull_axis_z),
                (self.strut_thickness * self.strut_length * (-zb), zb / 2),
                (-seg * self.strut_length, z_seg)]

    def displaced_volume(self):
        """Geometric displacement V, m^3: two hulls, each the union of its circle and its strut."""
        return float(2 * sum(v for v, _ in self._volumes()))

    def center_of_buoyancy(self):
        parts = self._volumes()
        return np.array([0.0, 0.0, sum(v * z for v, z in parts) / sum(v for v, _ in parts)])

    def waterplane(self):
        return _rect_waterplane([(0.0, y, self.strut_length, self.strut_thickness)
                                 for y in (-self.half_spacing, self.half_spacing)])

    def body(self, panel_size=None, *, omega_max=None, panels_per_wavelength=8.0, lid=True, water_depth=np.inf,
             rotation_center=(0.0, 0.0, 0.0)):
        """Capytaine FloatingBody (:func:`seaload.bem3d.swath`), mass and G set."""
        mm = self.mass_model()
        return swath(self.hull_length, self.hull_diameter, self.hull_spacing, self.draft, self.strut_length,
                     self.strut_thickness, panel_size=panel_size, omega_max=omega_max,
                     panels_per_wavelength=panels_per_wavelength, lid=lid, rotation_center=rotation_center,
                     water_depth=water_depth, center_of_mass=mm.center_of_gravity, mass=mm.mass)

    def hull_elements(self):
        """The two hulls as circular Morison cylinders (ends exposed)."""
        z = self.hull_axis_z
        return [cylinder((-self.hull_length / 2, y, z), (self.hull_length / 2, y, z), self.hull_diameter,
                         name=f"hull y={y:+g}") for y in (-self.half_spacing, self.half_spacing)]

    def column_elements(self):
        """The struts as surface-piercing rectangular elements from the hull to above the waterline.

        The element starts (segment area) / thickness above the chord where the strut meets the
        hull, so that hull cylinder + strut element displace the union's volume exactly (the
        circular segment above the chord is inside both).
        """
        zb, zt = self.strut_bottom_z + self._segment()[0] / self.strut_thickness, _ABOVE
        zc = (zb + zt) / 2
        return [pontoon((-self.strut_length / 2, y, zc), (self.strut_length / 2, y, zc), self.strut_thickness,
                        zt - zb, name=f"strut y={y:+g}") for y in (-self.half_spacing, self.half_spacing)]

    def section(self, *, with_strut=True, n_arc=48, n_panels=40, panel_size=None):
        """Twin-hull section: circles with their struts (or the bare submerged circles at the hull ends)."""
        r, t = self.hull_diameter / 2, self.strut_thickness
        if not with_strut:
            one = submerged_circle(r, -self.hull_axis_z, n_panels=n_panels)
        else:
            phs = np.arcsin(t / (2 * r))
            phi = np.linspace(phs, 2 * np.pi - phs, n_arc + 1)
            arc = np.column_stack([r * np.sin(phi), self.hull_axis_z + r * np.cos(phi)])
            outline = np.vstack([[[t / 2, _ABOVE]], arc, [[-t / 2, _ABOVE]]])
            one = Section((Hull(outline),), n_panels=n_panels, panel_size=panel_size, name="swath hull + strut")
        return multi_hull(one, (-self.half_spacing, self.half_spacing), name=f"{self.name} hulls")

    def strip_hull(self, n_stations=20, *, n_panels=40, panel_size=None):
        """StripHull: hull + strut sections over the strut, bare submerged hulls beyond it."""
        mid = prismatic(self.section(n_panels=n_panels, panel_size=panel_size), self.strut_length, n_stations)
        bare = self.section(with_strut=False, n_panels=n_panels)
        ends = (self.hull_length - self.strut_length) / 2
        strips = list(mid.strips)
        if ends > 0:
            strips = ([Strip(-self.hull_length / 2, -self.strut_length / 2, bare, True)] + strips
                      + [Strip(self.strut_length / 2, self.hull_length / 2, bare, True)])
        return StripHull(strips, name=self.name)


def structure(name, *, rho=DEFAULTS["rho"], g=DEFAULTS["g"]):
    """The structure model ``name`` (one of :data:`STRUCTURES`): MSV, Simon Stevin, SWATH, GVA 4000.

    Main choices (every value with its source or assumption: :data:`seaload.structures.STRUCTURE_DATA`):

    ==========================  =====================================================================
    msv_transit / _survival     L = 89 m box pontoons b = 13.2 m, h = 8.75 m, p = 52.3 m; d = 8.0 m
                                (illegible, fixed by B-T2's Morison A44) / 12.7 m (b/d = 1.04);
                                6 columns D = 9 m (assumed); KG = 2.25 d / 1.20 d
    simon_stevin_transit        L = 100 m, d = 6.1 m, b = 25.0 m, p = 42.3 m, h = 6.85 m (assumed);
                                roll radius 0.374 (p + b) (OCR 0.874 rejected); columns dry
    swath                       L = 80 m, circular hulls D = 10.67 m, p = 24 m, d = 16 m (from the
                                standing wave at lambda/L = 0.6), struts 72 x 3.5 m (assumed)
    gva4000_operational/transit box pontoons 76.1 (equivalent of 80.6 with rounded ends) x 15.7 x 7.5 m,
                                p = 51.7 m, 4 columns D = 12.9 m at x = +-27.35 m, 2 transverse braces
                                D = 3.04 m at 11.5 m above base (assumed); d = 20.5 / 7.2 m;
                                hydrostatics from the geometry (C-T1/C-T3 GM values inconsistent)
    ==========================  =====================================================================

    Pitch radii (not in B-T1) are 0.33 L, yaw radii from k_zz^2 = k_xx^2 + k_yy^2 - 2 (KG/2)^2;
    the mass is rho x the geometric displacement (free floating in equilibrium).
    """
    if name not in STRUCTURE_DATA:
        raise ValueError(f"unknown structure {name!r}: expected one of {list(STRUCTURES)}")
    data = STRUCTURE_DATA[name]
    cls = Swath if data["kind"] == "swath" else SemiSubmersible
    return cls(name, data, rho=rho, g=g)

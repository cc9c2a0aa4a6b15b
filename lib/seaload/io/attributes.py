"""One table of ``long_name``/``units`` for every name the workbook writes.

Applied once, at the end of each builder, by :func:`seaload.io.finalize_dataset`
(xarray drops attrs through most operations).  Coefficients whose unit depends
on the dof pair say so in words; 2D (section) datasets are per unit length and
their ``attrs["per_unit_length"]`` is ``1``.
"""

_BY_DOF = "SI, by dof pair"

VARIABLE_ATTRS = {
    # coordinates (Capytaine's spelling and units)
    "omega": {"long_name": "Angular frequency", "units": "rad/s"},
    "freq": {"long_name": "Frequency", "units": "Hz"},
    "period": {"long_name": "Period", "units": "s"},
    "wavenumber": {"long_name": "Angular wavenumber", "units": "rad/m"},
    "wavelength": {"long_name": "Wave length", "units": "m"},
    "wave_direction": {"long_name": "Wave direction (of propagation)", "units": "rad"},
    "radiating_dof": {"long_name": "Radiating degree of freedom", "units": "1"},
    "influenced_dof": {"long_name": "Influenced degree of freedom", "units": "1"},
    "rho": {"long_name": "Fluid density", "units": "kg/m^3"},
    "g": {"long_name": "Gravity acceleration", "units": "m/s^2"},
    "water_depth": {"long_name": "Water depth", "units": "m"},
    "side": {"long_name": "Far-field side (+: y > 0)", "units": "1"},
    "hull": {"long_name": "Hull index", "units": "1"},
    "x": {"long_name": "Longitudinal station", "units": "m"},
    "complex": {"long_name": "Real and imaginary parts", "units": "1"},
    # hydrodynamic coefficients and forces
    "added_mass": {"long_name": "Added mass", "units": f"kg, kg m or kg m^2 ({_BY_DOF})"},
    "radiation_damping": {"long_name": "Radiation damping", "units": f"kg/s, kg m/s or kg m^2/s ({_BY_DOF})"},
    "excitation_force": {"long_name": "Excitation force per unit wave amplitude", "units": "N/m or N m/m (force or moment per metre of wave amplitude)"},
    "Froude_Krylov_force": {"long_name": "Froude-Krylov force per unit wave amplitude", "units": "N/m or N m/m (force or moment per metre of wave amplitude)"},
    "diffraction_force": {"long_name": "Diffraction force per unit wave amplitude", "units": "N/m or N m/m (force or moment per metre of wave amplitude)"},
    "drag_force": {"long_name": "Linearised drag excitation per unit wave amplitude (Morison)", "units": "N/m or N m/m (force or moment per metre of wave amplitude)"},
    "excitation_force_haskind": {"long_name": "Excitation force per unit wave amplitude, Haskind relation", "units": "N/m or N m/m (force or moment per metre of wave amplitude)"},
    "hydrostatic_stiffness": {"long_name": "Hydrostatic stiffness", "units": f"N/m, N or N m ({_BY_DOF})"},
    "inertia_matrix": {"long_name": "Inertia matrix", "units": f"kg, kg m or kg m^2 ({_BY_DOF})"},
    "radiated_wave_amplitude": {"long_name": "Far-field radiated wave amplitude per unit motion amplitude", "units": "m/m or m/rad"},
    "scattered_wave_amplitude": {"long_name": "Far-field scattered wave amplitude per unit incident amplitude", "units": "1"},
    "RAO": {"long_name": "Response amplitude operator", "units": "m/m or rad/m"},
    "drift_force": {"long_name": "Mean drift force per unit wave amplitude squared", "units": "N/m^2 or N m/m^2"},
    "irregular_frequency": {"long_name": "Irregular frequency", "units": "rad/s"},
    "phase_velocity": {"long_name": "Phase velocity", "units": "m/s"},
    "group_velocity": {"long_name": "Group velocity", "units": "m/s"},
    "wave_elevation": {"long_name": "Wave elevation amplitude", "units": "m"},
    "velocity_amplitude": {"long_name": "Fluid velocity amplitude per unit wave amplitude", "units": "1/s"},
    "pressure_amplitude": {"long_name": "Dynamic pressure amplitude per unit wave amplitude", "units": "Pa/m"},
    "z": {"long_name": "Vertical coordinate (up)", "units": "m"},
    "spectrum": {"long_name": "Spectrum model", "units": "1"},
    # labels and indices of the workbook's stacked datasets
    "method": {"long_name": "Method", "units": "1"},
    "solver": {"long_name": "Solver", "units": "1"},
    "case": {"long_name": "Case", "units": "1"},
    "structure": {"long_name": "Structure", "units": "1"},
    "body": {"long_name": "Body", "units": "1"},
    "barge": {"long_name": "Barge", "units": "1"},
    "load": {"long_name": "Sectional load component (Fx, Fy, Fz: force; Mx, My, Mz: moment)", "units": "1"},
    "load_method": {"long_name": "Method of the sectional load", "units": "1"},
    "split": {"long_name": "Split of the diffraction force between the hulls", "units": "1"},
    "distribution": {"long_name": "Distribution of the diffraction force between the hulls", "units": "1"},
    "drift_method": {"long_name": "Drift-force route (near, middle or far field)", "units": "1"},
    "drift_dof": {"long_name": "Drift-force component", "units": "1"},
    "removal": {"long_name": "Integral equation: ordinary or with irregular-frequency removal (lid)", "units": "1"},
    "resonant_dof": {"long_name": "Resonant degree of freedom", "units": "1"},
    "frequency_index": {"long_name": "Index of the frequency on this case's grid", "units": "1"},
    "heading": {"long_name": "Wave heading", "units": "deg"},
    "forward_speed": {"long_name": "Forward speed", "units": "m/s"},
    "lambda_over_L": {"long_name": "Wave length / structure length", "units": "1"},
    "ka": {"long_name": "ka (a half-beam)", "units": "1"},
    "length_over_half_beam": {"long_name": "Half-length / half-beam l/a", "units": "1"},
    "depth_over_draft": {"long_name": "Water depth / draft d/h", "units": "1"},
    "depth_over_half_beam": {"long_name": "Water depth / half-beam d/a", "units": "1"},
    "beam_over_draft": {"long_name": "Beam / draft B/h", "units": "1"},
    # 2D split forces of paper C's section study (per metre of section)
    "section_diffraction_force_per_hull": {"long_name": "2D diffraction force on each hull per unit wave amplitude, by split",
                                           "units": "N/m^2 or N m/m^2 (per metre of section and of wave amplitude)"},
    "section_direct_diffraction_force": {"long_name": "2D diffraction force on each hull per unit wave amplitude, by direct pressure integration",
                                         "units": "N/m^2 or N m/m^2 (per metre of section and of wave amplitude)"},
    # spectra and statistics
    "spectral_density": {"long_name": "Wave spectral density", "units": "m^2 s/rad"},
    "significant_wave_height": {"long_name": "Significant wave height", "units": "m", "standard_name": "sea_surface_wave_significant_height"},
}


#: Units of the coefficients and forces of a 2D (section, strip) dataset: per metre of length.
PER_LENGTH_UNITS = {
    "added_mass": f"kg/m, kg m/m or kg m^2/m ({_BY_DOF}, per metre of length)",
    "radiation_damping": f"kg/(s m), kg/s or kg m/s ({_BY_DOF}, per metre of length)",
    "excitation_force": "N/m^2 or N m/m^2 (per metre of length and of wave amplitude)",
    "Froude_Krylov_force": "N/m^2 or N m/m^2 (per metre of length and of wave amplitude)",
    "diffraction_force": "N/m^2 or N m/m^2 (per metre of length and of wave amplitude)",
    "drag_force": "N/m^2 or N m/m^2 (per metre of length and of wave amplitude)",
    "excitation_force_haskind": "N/m^2 or N m/m^2 (per metre of length and of wave amplitude)",
    "hydrostatic_stiffness": f"N/m^2, N/m or N ({_BY_DOF}, per metre of length)",
    "inertia_matrix": f"kg/m, kg or kg m ({_BY_DOF}, per metre of length)",
}


def attrs_for(name, *, per_unit_length=False):
    """Return a copy of the attrs of ``name`` (empty dict if the table does not know it).

    ``per_unit_length``: a 2D dataset's coefficients and forces are per metre
    of length (:data:`PER_LENGTH_UNITS`).
    """
    out = dict(VARIABLE_ATTRS.get(name, {}))
    if per_unit_length and name in PER_LENGTH_UNITS:
        out["units"] = PER_LENGTH_UNITS[name]
    return out

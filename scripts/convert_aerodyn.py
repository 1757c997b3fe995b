#!/usr/bin/env python3
"""Converts an OpenFAST rotor (AeroDyn v15 + ElastoDyn decks) into the project's rotor YAML
(tdsim/aero/rotor.hpp). Plain python3. Lengths in m, angles in deg, Re as a number.

Usage: scripts/convert_aerodyn.py AERODYN.dat ELASTODYN.dat BLADE.dat AIRFOIL_DIR \
           ELASTODYN_BLADE.dat SERVODYN.dat > turbine.yaml
       scripts/convert_aerodyn.py --tower ELASTODYN_TOWER.dat BASE_HEIGHT \
           [TOP_HEIGHT BASE_DIAMETER TOP_DIAMETER CD] > tower.yaml
The AeroDyn file gives the airfoil order (AFNames, looked up by file name in AIRFOIL_DIR), the air
density and viscosity; ElastoDyn the rotor geometry and the nacelle, hub and drivetrain masses;
BLADE the AeroDyn v15 blade file; ELASTODYN_BLADE the blade's distributed mass (integrated by
trapezoids, times AdjBlMs, into its mass and first and second moments about the root) and its
structure (sections, mode shapes, damping); ElastoDyn's TwrFile the tower's structure; SERVODYN the
generator efficiency and the yaw spring and damper. With --tower, only a tower (e.g. the onshore
one), its flexible part starting BASE_HEIGHT m above the ground or the still water line; with the
four numbers after it, the aerodynamic stations of a linear taper up to TOP_HEIGHT.
"""
import math
import os
import sys

# AeroDyn's values for "default" AirDens and KinVisc (AeroDyn v15 input documentation).
DEFAULT_AIR_DENSITY = 1.225
DEFAULT_KINEMATIC_VISCOSITY = 1.464e-5


def meaningful_lines(path):
    with open(path) as f:
        for line in f:
            words = line.split("!")[0].split()
            if words:
                yield words


def key_values(path):
    """The first token of every "value Key ..." line, keyed by Key."""
    values = {}
    for words in meaningful_lines(path):
        if len(words) >= 2:
            values.setdefault(words[1], words[0])
    return values


def number_or_default(text, default):
    return default if text.strip('"').lower() == "default" else float(text)


def airfoil_names(aerodyn_path):
    with open(aerodyn_path) as f:
        lines = f.readlines()
    for i, line in enumerate(lines):
        words = line.split()
        if len(words) >= 2 and words[1] == "NumAFfiles":
            count = int(words[0])
            return [os.path.basename(lines[i + 1 + k].split()[0].strip('"')) for k in range(count)]
    raise SystemExit(f"{aerodyn_path}: no NumAFfiles")


def read_table(path, count_key, columns):
    """The first `columns` numbers of each row of the table whose row count is "count count_key",
    after its two header lines (AeroDyn's blade and tower tables)."""
    rows = list(meaningful_lines(path))
    for i, words in enumerate(rows):
        if len(words) >= 2 and words[1] == count_key:
            count = int(words[0])
            return [[float(v) for v in r[:columns]] for r in rows[i + 3 : i + 3 + count]]
    raise SystemExit(f"{path}: no {count_key}")


def read_blade(path):
    return read_table(path, "NumBlNds", 7)


def distributed_table(path, first_header, count_key, columns):
    """An ElastoDyn table of distributed properties: the `columns` first numbers of the `count_key`
    rows after its header line (starting with `first_header`) and its units line."""
    values = key_values(path)
    rows = list(meaningful_lines(path))
    for i, words in enumerate(rows):
        if words[0] == first_header:
            count = int(values[count_key])
            return [[float(v) for v in r[:columns]] for r in rows[i + 2 : i + 2 + count]]
    raise SystemExit(f"{path}: no table of distributed properties ({first_header} ...)")


def require_unit_tuners(path, keys):
    values = key_values(path)
    for key in keys:
        if float(values[key]) != 1.0:
            raise SystemExit(f"{path}: {key} = {values[key]}: modal stiffness tuners other than 1 are not supported")


def mode_shapes(path, prefix, count):
    """ElastoDyn's mode-shape polynomials prefix1Sh(2..6), prefix2Sh(2..6), …: coefficients of x^2 … x^6."""
    values = key_values(path)
    return [[float(values[f"{prefix}{m}Sh({k})" if count > 1 else f"{prefix}Sh({k})"]) for k in range(2, 7)]
            for m in range(1, count + 1)]


def write_plane(out, indent, name, damping_percent, shapes):
    out.write(f"{indent}{name}:\n")
    out.write(f"{indent}  damping_ratios: [{', '.join(fmt(d / 100.0) for d in damping_percent)}]   # of critical\n")
    out.write(f"{indent}  mode_shapes:   # ElastoDyn's polynomials: coefficients of x^2 ... x^6\n")
    for shape in shapes:
        out.write(f"{indent}    - [{', '.join(fmt(c) for c in shape)}]\n")


def write_tower_structure(out, path, base_height):
    """The ElastoDyn tower file as `tower.structure` (tdsim/turbine/turbine_definition.hpp), its mass
    and stiffness adjustment factors applied."""
    values = key_values(path)
    require_unit_tuners(path, ["FAStTunr(1)", "FAStTunr(2)", "SSStTunr(1)", "SSStTunr(2)"])
    mass, fore_aft, side_side = (float(values[k]) for k in ("AdjTwMa", "AdjFASt", "AdjSSSt"))
    out.write(f"  structure:   # {os.path.basename(path)} (ElastoDyn), adjustment factors applied\n")
    out.write(f"    base_height: {fmt(base_height)}   # m above the ground or the still water line: the flexible tower's root (TowerBsHt)\n")
    out.write("    # fraction of the flexible length, mass per length (kg/m), EI fore-aft, EI side-side (N m^2)\n")
    out.write("    sections:\n")
    for f, m, fa, ss in distributed_table(path, "HtFract", "NTwInpSt", 4):
        out.write(f"      - [{fmt(f)}, {scaled(m, mass)}, {scaled(fa, fore_aft)}, {scaled(ss, side_side)}]\n")
    write_plane(out, "    ", "fore_aft", [float(values[f"TwrFADmp({m})"]) for m in (1, 2)], mode_shapes(path, "TwFAM", 2))
    write_plane(out, "    ", "side_side", [float(values[f"TwrSSDmp({m})"]) for m in (1, 2)], mode_shapes(path, "TwSSM", 2))


def write_blade_structure(out, path):
    values = key_values(path)
    require_unit_tuners(path, ["FlStTunr(1)", "FlStTunr(2)"])
    mass, flap, edge = (float(values[k]) for k in ("AdjBlMs", "AdjFlSt", "AdjEdSt"))
    out.write(f"  structure:   # {os.path.basename(path)} (ElastoDyn), adjustment factors applied\n")
    out.write("    # fraction of the span, pitch axis (fraction of chord), structural twist (deg), mass per length (kg/m),\n")
    out.write("    # EI flapwise, EI edgewise (N m^2)\n")
    out.write("    sections:\n")
    for f, axis, twist, m, fl, ed in distributed_table(path, "BlFract", "NBlInpSt", 6):
        out.write(f"      - [{fmt(f)}, {fmt(axis)}, {fmt(twist)}, {scaled(m, mass)}, {scaled(fl, flap)}, {scaled(ed, edge)}]\n")
    write_plane(out, "    ", "flap", [float(values[f"BldFlDmp({m})"]) for m in (1, 2)], mode_shapes(path, "BldFl", 2))
    write_plane(out, "    ", "edge", [float(values["BldEdDmp(1)"])], mode_shapes(path, "BldEdg", 1))


def blade_mass_moments(path, length):
    """Mass (kg), first (kg m) and second (kg m^2) moments about the root of an ElastoDyn blade file."""
    adjust = float(key_values(path)["AdjBlMs"])
    table = distributed_table(path, "BlFract", "NBlInpSt", 4)
    moments = [0.0, 0.0, 0.0]
    for (f0, _p0, _t0, m0), (f1, _p1, _t1, m1) in zip(table, table[1:]):
        r0, r1 = f0 * length, f1 * length
        for k in range(3):
            moments[k] += 0.5 * (r1 - r0) * adjust * (m0 * r0**k + m1 * r1**k)
    return moments


def read_tower(aerodyn_path):
    """AeroDyn's tower table: elevation (m), diameter (m), drag coefficient, per node."""
    return read_table(aerodyn_path, "NumTwrNds", 3)


def read_airfoil(path):
    rows = list(meaningful_lines(path))
    tables = []
    i = 0
    while i < len(rows):
        words = rows[i]
        if len(words) >= 2 and words[1] == "Re":
            tables.append({"reynolds": float(words[0]) * 1e6, "user_property": 0.0, "polar": []})
        elif len(words) >= 2 and words[1] == "UserProp":
            tables[-1]["user_property"] = float(words[0])
        elif len(words) >= 2 and words[1] == "NumAlf":
            count = int(words[0])
            tables[-1]["polar"] = [[float(v) for v in r[:4]] for r in rows[i + 1 : i + 1 + count]]
            i += count
        i += 1
    return tables


def scaled(value, factor):
    """value × factor to 9 significant digits (the factors' precision), as fmt writes it."""
    return fmt(float(f"{value * factor:.9g}"))


def fmt(x):
    return repr(float(x)) if x != int(x) or abs(x) >= 1e15 else f"{x:.1f}"


def main(argv):
    if len(argv) in (4, 8) and argv[1] == "--tower":
        out = sys.stdout
        out.write(
            "# NREL 5 MW tower (tdsim/turbine/turbine_definition.hpp, `tower:`), converted by\n"
            "# scripts/convert_aerodyn.py --tower from OpenFAST's r-test deck\n"
            f"# {os.path.basename(argv[2])} (Jonkman et al. 2009, NREL/TP-500-38060). SI units.\n"
            "tower:\n"
        )
        if len(argv) == 8:  # a linear taper for the aerodynamics: top height, base and top diameter, Cd
            top, base_diameter, top_diameter, drag = (float(v) for v in argv[4:])
            base = float(argv[3])
            out.write("  # elevation (m), diameter (m), drag coefficient: a linear taper (Jonkman et al. 2009, §6)\n")
            out.write("  stations:\n")
            for k in range(11):
                f = k / 10.0
                elevation, diameter = base + f * (top - base), base_diameter + f * (top_diameter - base_diameter)
                out.write(f"    - [{fmt(round(elevation, 6))}, {fmt(round(diameter, 6))}, {fmt(drag)}]\n")
        write_tower_structure(out, argv[2], float(argv[3]))
        return
    if len(argv) != 7:
        raise SystemExit(__doc__)
    aerodyn, elastodyn, blade, airfoil_dir, structural_blade, servodyn = argv[1:]
    ad = key_values(aerodyn)
    ed = key_values(elastodyn)
    names = airfoil_names(aerodyn)
    tip_radius = float(ed["TipRad"])
    hub_radius = float(ed["HubRad"])
    tilt = float(ed["ShftTilt"])
    overhang = float(ed["OverHang"])
    # Rotor apex above the still water level: tower top, shaft above it, overhang along the tilted shaft.
    hub_height = float(ed["TowerHt"]) + float(ed["Twr2Shft"]) + overhang * math.sin(math.radians(tilt))
    out = sys.stdout
    out.write(
        "# NREL 5 MW reference turbine (tdsim/turbine/turbine_definition.hpp): rotor aerodynamics, nacelle, hub,\n"
        "# blade and drivetrain masses, controller. SI units, angles in deg.\n"
        "# Converted by scripts/convert_aerodyn.py from the public OpenFAST r-test decks\n"
        "# (5MW_Baseline AeroDyn v15 blade, airfoil and ElastoDyn blade files, OC3 Hywind AeroDyn, ElastoDyn and\n"
        "# ServoDyn files) of\n"
        "# J. Jonkman, S. Butterfield, W. Musial, G. Scott (2009), Definition of a 5-MW Reference Wind\n"
        "# Turbine for Offshore System Development, NREL/TP-500-38060.\n"
        "# Airfoils: DU and NACA64 polars from DOWEC (corrected for rotational stall delay and by Viterna\n"
        "# by J. Jonkman with AirfoilPrep); cylinders with Cd 0.5 / 0.35.\n"
        "rotor:\n"
    )
    out.write(f"  blades: {int(ed['NumBl'])}\n")
    out.write(f"  hub_radius: {fmt(hub_radius)}   # m\n")
    out.write(f"  tip_radius: {fmt(tip_radius)}   # m\n")
    out.write(f"  precone_deg: {fmt(float(ed['PreCone(1)']))}\n")
    out.write(f"  shaft_tilt_deg: {fmt(tilt)}\n")
    out.write(f"  overhang: {fmt(overhang)}   # m\n")
    out.write(f"  hub_height: {round(hub_height, 4)}   # m, TowerHt + Twr2Shft + OverHang sin(ShftTilt) (ElastoDyn)\n")
    out.write(f"  air_density: {number_or_default(ad['AirDens'], DEFAULT_AIR_DENSITY)}   # kg/m^3\n")
    out.write(f"  kinematic_viscosity: {number_or_default(ad['KinVisc'], DEFAULT_KINEMATIC_VISCOSITY)}   # m^2/s\n")
    out.write("  # span from the blade root (m), chord (m), twist (deg, towards feather), airfoil\n")
    out.write("  nodes:\n")
    for span, _crv, _swp, _crv_ang, twist, chord, af in read_blade(blade):
        name = os.path.splitext(names[int(af) - 1])[0]
        out.write(f"    - {{span: {fmt(span)}, chord: {fmt(chord)}, twist_deg: {fmt(twist)}, airfoil: {name}}}\n")
    out.write("  airfoils:\n")
    for file_name in names:
        out.write(f"    - name: {os.path.splitext(file_name)[0]}\n")
        out.write("      tables:\n")
        for table in read_airfoil(os.path.join(airfoil_dir, file_name)):
            out.write(f"        - reynolds: {fmt(table['reynolds'])}\n")
            if table["user_property"] != 0.0:
                out.write(f"          user_property: {fmt(table['user_property'])}\n")
            out.write("          # alpha (deg), cl, cd, cm\n")
            out.write("          polar:\n")
            for row in table["polar"]:
                out.write("            - [" + ", ".join(fmt(v) for v in row) + "]\n")
    out.write("# AeroDyn's tower influence (TwrPotent 1: baseline potential flow) and its tower table. The BEM\n"
              "# residual's tolerance: 1e-6 moves the loads by < 1e-4 (tdsim/src/turbine/README.md) and saves a\n"
              "# residual per solve in the time domain.\n")
    out.write(f"aerodynamics: {{tower_potential: {'true' if int(ad['TwrPotent']) == 1 else 'false'}, tolerance: 1e-6}}\n")
    out.write("tower:\n")
    out.write("  # elevation above the still water line (m), diameter (m), drag coefficient\n")
    out.write("  stations:\n")
    for row in read_tower(aerodyn):
        out.write("    - [" + ", ".join(fmt(v) for v in row) + "]\n")
    tower_file = os.path.join(os.path.dirname(elastodyn), ed["TwrFile"].strip('"'))
    write_tower_structure(out, tower_file, float(ed["TowerBsHt"]))
    nacelle_mass = float(ed["NacMass"])
    cog = [float(ed["NacCMxn"]), float(ed["NacCMyn"]), float(ed["NacCMzn"])]
    # ElastoDyn gives the nacelle's inertia about the yaw axis only: about its cog, the rest.
    yaw_inertia = float(ed["NacYIner"]) - nacelle_mass * (cog[0] ** 2 + cog[1] ** 2)
    mass, first, second = blade_mass_moments(structural_blade, tip_radius - hub_radius)
    out.write("# Masses from ElastoDyn; the nacelle axes have x downwind, z up the yaw axis, origin at the tower top.\n")
    out.write("nacelle:\n")
    out.write(f"  shaft_height: {fmt(float(ed['Twr2Shft']))}   # m, tower top to the shaft (Twr2Shft)\n")
    out.write(f"  mass: {fmt(nacelle_mass)}   # kg\n")
    out.write(f"  cog: [{', '.join(fmt(c) for c in cog)}]   # m, from the tower top\n")
    out.write(f"  inertia: [0, 0, {fmt(round(yaw_inertia, 3))}]   # kg m^2 about the cog (NacYIner less m d^2)\n")
    sd = key_values(servodyn)
    out.write(f"  yaw_stiffness: {fmt(float(sd['YawSpr']))}   # N m/rad (ServoDyn's YawSpr)\n")
    out.write(f"  yaw_damping: {fmt(float(sd['YawDamp']))}   # N m s/rad (ServoDyn's YawDamp)\n")
    out.write("hub:\n")
    out.write(f"  mass: {fmt(float(ed['HubMass']))}   # kg\n")
    out.write(f"  inertia: {fmt(float(ed['HubIner']))}   # kg m^2 about the shaft\n")
    out.write(f"  cm: {fmt(float(ed['HubCM']))}   # m, apex to the hub's cog, downwind\n")
    out.write("blades:   # each, about the root; the distributed mass of the ElastoDyn blade file times AdjBlMs\n")
    out.write(f"  mass: {round(mass, 1)}   # kg\n")
    out.write(f"  first_moment: {round(first, 0)}   # kg m\n")
    out.write(f"  second_moment: {round(second, 0)}   # kg m^2\n")
    write_blade_structure(out, structural_blade)
    out.write("drivetrain:\n")
    out.write(f"  gearbox_ratio: {fmt(float(ed['GBRatio']))}\n")
    out.write(f"  generator_inertia: {fmt(float(ed['GenIner']))}   # kg m^2 about the high-speed shaft\n")
    out.write(f"  generator_efficiency: {round(float(sd['GenEff']) / 100.0, 6)}\n")
    out.write(f"  torsional_stiffness: {fmt(float(ed['DTTorSpr']))}   # N m/rad, low-speed shaft (DTTorSpr)\n")
    out.write(f"  torsional_damping: {fmt(float(ed['DTTorDmp']))}   # N m s/rad (DTTorDmp)\n")
    out.write("controller: {preset: onshore}   # Jonkman 2009's baseline (tdsim/control/baseline_controller.hpp)\n")


if __name__ == "__main__":
    main(sys.argv)

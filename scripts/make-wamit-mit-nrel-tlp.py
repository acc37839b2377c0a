#!/usr/bin/env python3
"""WAMIT-format potential-flow coefficients of the MIT/NREL 5-MW TLP hull, made with Capytaine.

Hull (cases/mit-nrel-5mw-tlp-planar.toml, ../shared/PLATFORMS.md): one vertical circular
column, diameter 18 m, from z = -47.89 m to the still-water level, in water 200 m deep,
rho = 1025 kg/m^3, g = 9.81 m/s^2. Origin (and rotation centre) on the axis at the still-water
level, as the planar model's.

Mesh: capytaine.mesh_vertical_cylinder, resolution (nr, ntheta, nz) = (6, 32, 24) over a cylinder
that extends 2 m above the surface, clipped to its immersed part (wall + bottom), plus a lid at
z = 0 (capytaine's irregular-frequency removal). Frequencies: omega = 0 and infinity (the
limits) and 0.05 .. 3.0 rad/s in steps of 0.05 rad/s (60 frequencies); heading 0.
Output with ULEN = 1 m (length_scale = 1): cases/wamit/mit-nrel-5mw-tlp.{1,3,hst}.

Usage: python scripts/make-wamit-mit-nrel-tlp.py [OUTPUT_ROOT]   (capytaine 3.0 from PyPI)
"""
import sys
import numpy as np
import capytaine as cpt
from capytaine.io.wamit import export_to_wamit

RHO, G, DEPTH = 1025.0, 9.81, 200.0
RADIUS, DRAFT, FREEBOARD = 9.0, 47.89, 2.0


def main(root):
    length = DRAFT + FREEBOARD
    mesh = cpt.mesh_vertical_cylinder(
        length=length, radius=RADIUS, center=(0.0, 0.0, FREEBOARD - 0.5 * length),
        resolution=(6, 32, 24),
    ).immersed_part()
    lid = mesh.generate_lid(z=0.0)
    body = cpt.FloatingBody(
        mesh=mesh, lid_mesh=lid,
        dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
        center_of_mass=(0.0, 0.0, 0.0), mass=RHO * np.pi * RADIUS**2 * DRAFT,
        name="mit-nrel-5mw-tlp",
    )
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    omegas = np.concatenate([[np.inf], np.arange(1, 61) * 0.05])
    grid = {
        "omega": omegas, "wave_direction": [0.0], "radiating_dof": list(body.dofs),
        "water_depth": DEPTH, "rho": RHO, "g": G,
    }
    import xarray as xr
    test_matrix = xr.Dataset(coords=grid)
    ds = cpt.BEMSolver().fill_dataset(test_matrix, body, hydrostatics=True)
    ds["hydrostatic_stiffness"] = body.hydrostatic_stiffness
    import logging
    logging.basicConfig(level=logging.INFO)
    export_to_wamit(ds, root, exports=("1", "3", "hst"))
    print(f"panels: {mesh.nb_faces} hull + {lid.nb_faces} lid; wrote {root}.1, .3, .hst")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "cases/wamit/mit-nrel-5mw-tlp")

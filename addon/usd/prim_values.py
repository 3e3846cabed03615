"""Placing values on prims: our column-vector matrices as USD transforms, numpy arrays as Vt
arrays, face-varying primvars."""
from __future__ import annotations

import numpy as np


def gf_matrix(usd, column_major: np.ndarray):
    """Our (4, 4) matrices act on column vectors; Gf's on row vectors."""
    return usd.Gf.Matrix4d(np.asarray(column_major, dtype=np.float64).T.tolist())


def set_transform(usd, xformable, matrix: np.ndarray) -> None:
    xformable.AddTransformOp().Set(gf_matrix(usd, matrix))


def vt_array(usd, kind: str, array: np.ndarray):
    return getattr(usd.Vt, kind).FromNumpy(np.ascontiguousarray(array))


def face_varying(usd, mesh_prim, name: str, type_name, values):
    primvar = usd.UsdGeom.PrimvarsAPI(mesh_prim).CreatePrimvar(name, type_name, usd.UsdGeom.Tokens.faceVarying)
    primvar.Set(values)
    return primvar

"""Preview meshes: streams by semantic, unit normals, tangent frames, winding, OBJ files."""

from __future__ import annotations

import numpy as np
import pytest

from fxc.runtime import meshes

GEOMETRY = ["sphere", "torus", "cube", "plane", "cylinder"]


@pytest.mark.parametrize("name", GEOMETRY)
def test_geometry_meshes_have_every_stream_and_a_tangent_frame(name):
    m = meshes.mesh(name)
    assert set(m.streams) == {"POSITION0", "NORMAL0", "TEXCOORD0", "TANGENT0", "BINORMAL0"}
    n, t, b = m.streams["NORMAL0"], m.streams["TANGENT0"], m.streams["BINORMAL0"]
    for v in (n, t, b):
        assert np.allclose(np.linalg.norm(v, axis=1), 1, atol=1e-5)
    assert np.allclose(np.sum(n * t, axis=1), 0, atol=1e-4)
    assert np.allclose(np.sum(n * b, axis=1), 0, atol=1e-4)
    uv = m.streams["TEXCOORD0"]
    assert uv.min() >= 0 and uv.max() <= 1
    assert m.indices.max() < m.vertex_count and len(m.indices) % 3 == 0


@pytest.mark.parametrize("name", GEOMETRY)
def test_triangles_are_clockwise_seen_from_outside(name):
    m = meshes.mesh(name)
    p, n = m.streams["POSITION0"], m.streams["NORMAL0"]
    tri = m.indices.reshape(-1, 3)
    face = np.cross(p[tri[:, 1]] - p[tri[:, 0]], p[tri[:, 2]] - p[tri[:, 0]])
    area = np.linalg.norm(face, axis=1)
    real = area > 1e-9  # the sphere's poles have degenerate triangles
    facing = np.sum(face[real] * n[tri[real, 0]], axis=1)
    assert (facing < 0).all()  # Direct3D's front faces


@pytest.mark.parametrize("name", GEOMETRY)
def test_tangent_follows_u_and_binormal_follows_v(name):
    m = meshes.mesh(name)
    p, uv = m.streams["POSITION0"], m.streams["TEXCOORD0"]
    t, b = m.streams["TANGENT0"], m.streams["BINORMAL0"]
    tri = m.indices.reshape(-1, 3)
    e1, e2 = p[tri[:, 1]] - p[tri[:, 0]], p[tri[:, 2]] - p[tri[:, 0]]
    d1, d2 = uv[tri[:, 1]] - uv[tri[:, 0]], uv[tri[:, 2]] - uv[tri[:, 0]]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    ok = np.abs(det) > 1e-9
    dpdu = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2])[ok] / det[ok, None]
    dpdv = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1])[ok] / det[ok, None]
    # where the derivative vanishes (the sphere's poles) the frame is free
    su = np.linalg.norm(dpdu, axis=1) > 1e-4
    sv = np.linalg.norm(dpdv, axis=1) > 1e-4
    assert (np.sum(dpdu * t[tri[ok, 0]], axis=1)[su] > 0).mean() > 0.99
    assert (np.sum(dpdv * b[tri[ok, 0]], axis=1)[sv] > 0).mean() > 0.99


def test_fullscreen_quad_is_in_clip_space_with_top_left_uv():
    q = meshes.fullscreen_quad()
    assert q.primitive == "triangle_strip" and q.indices is None
    pos, uv = q.streams["POSITION0"], q.streams["TEXCOORD0"]
    top_left = np.argmin(pos[:, 0] - pos[:, 1])
    assert tuple(pos[top_left]) == (-1, 1, 0, 1) and tuple(uv[top_left]) == (0, 0)
    bottom_right = np.argmax(pos[:, 0] - pos[:, 1])
    assert tuple(uv[bottom_right]) == (1, 1)


def test_obj_with_quads_negative_indices_and_no_normals(tmp_path):
    f = tmp_path / "square.obj"
    f.write_text("# a unit square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf -4/-4 -3/-3 -2/-2 -1/-1\n")
    m = meshes.load_obj(f)
    assert m.vertex_count == 4 and len(m.indices) == 6
    assert np.allclose(m.streams["NORMAL0"], [0, 0, 1])
    assert np.allclose(m.streams["TANGENT0"], [1, 0, 0], atol=1e-6)
    assert np.allclose(m.streams["BINORMAL0"], [0, 1, 0], atol=1e-6)


def test_obj_errors_name_the_file_and_line(tmp_path):
    f = tmp_path / "bad.obj"
    f.write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    with pytest.raises(meshes.ObjError) as e:
        meshes.load_obj(f)
    assert str(e.value) == f"{f}:3: index 7 out of range (1..2)"
    with pytest.raises(meshes.ObjError, match="cannot read"):
        meshes.load_obj(tmp_path / "missing.obj")

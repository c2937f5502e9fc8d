"""Exact answers for the work-precision report: closed-form flow maps and an
independent reference integrator (numpy), written from the formulas in
Filters/FlowVolumeAnalyticFlows.h, not from the filter's code.

Every function takes points x (n x 3) and per-point times t (n) and returns the
positions phi_t(x) of the flow map.
"""
import math

import numpy as np


def rotation(x, t, omega=1.0):
    c, s = np.cos(omega * t), np.sin(omega * t)
    return np.stack([c * x[:, 0] - s * x[:, 1], s * x[:, 0] + c * x[:, 1], x[:, 2]], axis=1)


def expm_batch(m):
    """exp of a stack of 3x3 matrices (n x 3 x 3), the same scaling and
    squaring for all."""
    norm = np.abs(m).sum(axis=2).max() if len(m) else 0.0
    k = max(0, int(math.ceil(math.log2(norm))) + 4) if norm > 0 else 0
    b = m / 2.0 ** k
    term = np.broadcast_to(np.eye(3), m.shape).copy()
    out = term.copy()
    for i in range(1, 25):
        term = term @ b / i
        out = out + term
    for _ in range(k):
        out = out @ out
    return out


def linear(x, t, a):
    a = np.asarray(a, dtype=float).reshape(3, 3)
    e = expm_batch(a[None, :, :] * np.asarray(t, dtype=float)[:, None, None])
    return np.einsum("nij,nj->ni", e, x)


def path_distance(phi, velocity, x0, p, t0, iterations=12):
    """Distance from p to the exact trajectory through x0 (the nearest point
    near time t0, found by Gauss-Newton on the time): how far a stream line
    is from the exact one regardless of its time parametrisation."""
    t = np.array(t0, dtype=float)
    for _ in range(iterations):
        y = phi(x0, t)
        v = velocity(y)
        vv = np.maximum(np.einsum("ij,ij->i", v, v), 1e-300)
        t = t + np.einsum("ij,ij->i", p - y, v) / vv
    return np.linalg.norm(p - phi(x0, t), axis=1)


def abc(x, a=math.sqrt(3.0), b=math.sqrt(2.0), c=1.0):
    return np.stack([a * np.sin(x[:, 2]) + c * np.cos(x[:, 1]),
                     b * np.sin(x[:, 0]) + a * np.cos(x[:, 2]),
                     c * np.sin(x[:, 1]) + b * np.cos(x[:, 0])], axis=1)


def hill(x, u=1.0, a=1.0):
    s2 = x[:, 0] ** 2 + x[:, 1] ** 2
    z = x[:, 2]
    r2 = s2 + z * z
    inside = r2 <= a * a
    r = np.sqrt(r2)
    r3 = np.where(inside, 1.0, r2 * r)
    r5 = np.where(inside, 1.0, r2 * r2 * r)
    a3 = a ** 3
    uz = np.where(inside, 1.5 * u * (1.0 - (2.0 * s2 + z * z) / (a * a)),
                  -u * (1.0 - a3 / r3) - 1.5 * u * a3 * s2 / r5)
    us = np.where(inside, 1.5 * u * z / (a * a), 1.5 * u * a3 * z / r5)
    return np.stack([us * x[:, 0], us * x[:, 1], uz], axis=1)


def tornado(x, time=0.0):
    px, py, pz = x[:, 0], x[:, 1], x[:, 2]
    xc = 0.5 + 0.1 * np.sin(0.04 * time + 10.0 * pz)
    yc = 0.5 + 0.1 * np.cos(0.03 * time + 3.0 * pz)
    r = 0.1 + 0.4 * pz * pz + 0.1 * pz * np.sin(8.0 * pz)
    r2 = 0.2 + 0.1 * pz
    temp = np.sqrt((py - yc) ** 2 + (px - xc) ** 2)
    scale = np.abs(r - temp)
    scale = np.where(scale > r2, 0.8 - scale, 1.0)
    z0 = np.maximum(0.1 * (0.1 - temp * pz), 0.0)
    temp = np.sqrt(temp * temp + z0 * z0)
    scale = (r + r2 - temp) * scale / (temp + 1e-11)
    scale = scale / (1.0 + pz)
    return np.stack([scale * (py - yc) + 0.1 * (px - xc),
                     scale * -(px - xc) + 0.1 * (py - yc),
                     scale * z0], axis=1)


def _rk4(f, x, t, m):
    h = (t / m)[:, None]
    y = x.copy()
    for _ in range(m):
        k1 = f(y)
        k2 = f(y + 0.5 * h * k1)
        k3 = f(y + 0.5 * h * k2)
        k4 = f(y + h * k3)
        y = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return y


def _march(f, x, times, h, m_scale):
    """Positions of x (k x 3, starting at t = 0) at each of the sorted times,
    classic RK4 with about m_scale steps per h."""
    out = np.empty((len(times), len(x), 3))
    y, t0 = x.copy(), 0.0
    for j, t1 in enumerate(times):
        if t1 > t0:
            m = max(1, int(math.ceil((t1 - t0) / h))) * m_scale
            y = _rk4(f, y, np.full(len(y), t1 - t0), m)
        out[j] = y
        t0 = t1
    return out


def reference(f, x, t, h=2e-3):
    """phi_t(x) for the velocity f by classic RK4 with steps of about h, at h
    and h/2, Richardson-extrapolated. Returns (positions, estimated error of
    the positions: max over points of |y_h/2 - y_h| / 15). Points sharing a
    start point are integrated once through all their times."""
    t = np.asarray(t, dtype=float)
    if len(t) == 0:
        return x.copy(), 0.0
    starts, which = np.unique(x, axis=0, return_inverse=True)
    times, when = np.unique(t, return_inverse=True)
    which = which.reshape(-1)
    if len(times) > 256:  # many distinct times: integrate every point alone
        m = max(1, int(math.ceil(np.max(t) / h)))
        y1 = _rk4(f, x, t, m)
        y2 = _rk4(f, x, t, 2 * m)
    else:
        y1 = _march(f, starts, times, h, 1)[when, which]
        y2 = _march(f, starts, times, h, 2)[when, which]
    est = np.linalg.norm(y2 - y1, axis=1) / 15.0
    return y2 + (y2 - y1) / 15.0, float(est.max())


def tet_volumes(points, tets):
    a = points[tets[:, 0]]
    return np.einsum("ij,ij->i", np.cross(points[tets[:, 1]] - a, points[tets[:, 2]] - a),
                     points[tets[:, 3]] - a) / 6.0


def surface_distance(images, lo, h, p, uv, iterations=10):
    """Distance from points p (m x 3) to a surface given by the images
    (n x n x 3) of a square grid of pre-images (lower corner lo, spacing h
    in the pre-image plane's coordinates uv). uv (m x 2): starting pre-image
    coordinates. Gauss-Newton on the bilinear patches, moving across cells.
    Returns the distances, the pre-images of the nearest points and the
    surface tangents there (d/du, d/dv of the images)."""
    n = images.shape[0]
    uv = np.array(uv, dtype=float)
    for _ in range(iterations + 1):
        g = (uv - lo) / h
        ij = np.clip(np.floor(g).astype(np.int64), 0, n - 2)
        a = (g[:, 0] - ij[:, 0])[:, None]
        b = (g[:, 1] - ij[:, 1])[:, None]
        x00 = images[ij[:, 0], ij[:, 1]]
        x10 = images[ij[:, 0] + 1, ij[:, 1]]
        x01 = images[ij[:, 0], ij[:, 1] + 1]
        x11 = images[ij[:, 0] + 1, ij[:, 1] + 1]
        x = (1 - a) * (1 - b) * x00 + a * (1 - b) * x10 + (1 - a) * b * x01 + a * b * x11
        da = ((1 - b) * (x10 - x00) + b * (x11 - x01)) / h
        db = ((1 - a) * (x01 - x00) + a * (x11 - x10)) / h
        r = p - x
        jtj = np.stack([np.einsum("ij,ij->i", da, da), np.einsum("ij,ij->i", da, db),
                        np.einsum("ij,ij->i", db, db)], axis=1)
        jtr = np.stack([np.einsum("ij,ij->i", da, r), np.einsum("ij,ij->i", db, r)], axis=1)
        det = jtj[:, 0] * jtj[:, 2] - jtj[:, 1] ** 2
        det = np.where(np.abs(det) > 1e-300, det, 1e-300)
        du = (jtj[:, 2] * jtr[:, 0] - jtj[:, 1] * jtr[:, 1]) / det
        dv = (jtj[:, 0] * jtr[:, 1] - jtj[:, 1] * jtr[:, 0]) / det
        # Stay within one cell per iteration.
        du = np.clip(du, -h, h)
        dv = np.clip(dv, -h, h)
        uv = uv + np.stack([du, dv], axis=1)
    return np.linalg.norm(r, axis=1), uv, da, db


def gauss_newton_step(p, y, da, db):
    """The pre-image correction (du, dv) that moves the image y towards p
    along the surface (tangents da, db)."""
    r = p - y
    a11 = np.einsum("ij,ij->i", da, da)
    a12 = np.einsum("ij,ij->i", da, db)
    a22 = np.einsum("ij,ij->i", db, db)
    b1 = np.einsum("ij,ij->i", da, r)
    b2 = np.einsum("ij,ij->i", db, r)
    det = a11 * a22 - a12 ** 2
    det = np.where(np.abs(det) > 1e-300, det, 1e-300)
    return np.stack([(a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det], axis=1)


def plane_basis(normal):
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(n, a)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(n, e1)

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


def expm(a):
    """exp(a) of a 3x3 matrix: scaling and squaring with a degree-24 Taylor
    polynomial (round-off level for the norms used here)."""
    a = np.asarray(a, dtype=float)
    norm = np.abs(a).sum(axis=1).max()
    k = max(0, int(math.ceil(math.log2(norm))) + 4) if norm > 0 else 0
    b = a / 2.0 ** k
    term, out = np.eye(3), np.eye(3)
    for i in range(1, 25):
        term = term @ b / i
        out = out + term
    for _ in range(k):
        out = out @ out
    return out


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


def reference(f, x, t, h=2e-3):
    """phi_t(x) for the velocity f by classic RK4 with steps of about h, at h
    and h/2, Richardson-extrapolated. Returns (positions, estimated error of
    the positions: max over points of |y_h/2 - y_h| / 15)."""
    m = max(1, int(math.ceil(np.max(t) / h)))
    y1 = _rk4(f, x, t, m)
    y2 = _rk4(f, x, t, 2 * m)
    est = np.linalg.norm(y2 - y1, axis=1) / 15.0
    return y2 + (y2 - y1) / 15.0, float(est.max()) if len(est) else 0.0


def tet_volumes(points, tets):
    a = points[tets[:, 0]]
    return np.einsum("ij,ij->i", np.cross(points[tets[:, 1]] - a, points[tets[:, 2]] - a),
                     points[tets[:, 3]] - a) / 6.0

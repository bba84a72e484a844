#!/usr/bin/env python3
"""Independent Procrustes references for tests/test_metrics_scipy.cpp (numpy + scipy).

usage: procrustes_reference.py IN OUT

IN (whitespace separated, written by the C++ test):
  K N                    then K lines: X (3×N, row-major) followed by Y (3×N, row-major)
  F N                    then 2 lines: predicted and target trajectories, 3×(N·F) row-major,
                         frame f in columns [f·N, (f+1)·N)
OUT: K lines, one per set:
  s  R(9, row-major)  t(3)  aligned(3×N row-major)
  scipy_disparity  scipy_det  scipy_aligned(3×N row-major)
then one line: pa_mpjpe mpjpe (input units).

The similarity is the SPIN/HMR compute_similarity_transform (X onto Y) written from Umeyama's
formulas with numpy's LAPACK SVD. scipy.spatial.procrustes(Y.T, X.T) standardises both sets
(centred, unit Frobenius norm) and fits X onto Y with an orthogonal matrix that may be a
reflection; scipy_det is the determinant of that matrix, recomputed with
scipy.linalg.orthogonal_procrustes on the same standardised sets.
"""
import sys

import numpy as np
from scipy.linalg import orthogonal_procrustes
from scipy.spatial import procrustes


def similarity(X, Y):
    """(s, R, t) minimising sum ||s R x + t - y||^2 with det R = +1; X, Y are 3×N."""
    mu_x = X.mean(axis=1, keepdims=True)
    mu_y = Y.mean(axis=1, keepdims=True)
    Xc, Yc = X - mu_x, Y - mu_y
    var_x = np.sum(Xc ** 2)
    K = Xc @ Yc.T
    U, _, Vh = np.linalg.svd(K)
    V = Vh.T
    Z = np.eye(3)
    Z[-1, -1] = np.sign(np.linalg.det(U @ V.T))
    R = V @ Z @ U.T
    s = np.trace(R @ K) / var_x
    t = mu_y - s * (R @ mu_x)
    return s, R, t


def standardise(A):
    A = A - A.mean(axis=0)
    return A / np.linalg.norm(A)


def main(path_in, path_out):
    tokens = open(path_in).read().split()
    pos = 0

    def take(n):
        nonlocal pos
        out = np.array([float(v) for v in tokens[pos:pos + n]])
        pos += n
        return out

    lines = []
    K, N = (int(v) for v in take(2))
    for _ in range(K):
        X = take(3 * N).reshape(3, N)
        Y = take(3 * N).reshape(3, N)
        s, R, t = similarity(X, Y)
        aligned = s * (R @ X) + t
        _, mtx2, disparity = procrustes(Y.T, X.T)
        Q, _ = orthogonal_procrustes(standardise(Y.T), standardise(X.T))
        fields = [s, *R.ravel(), *t.ravel(), *aligned.ravel(), disparity, np.linalg.det(Q),
                  *mtx2.T.ravel()]
        lines.append(" ".join("%.17g" % v for v in fields))

    F, N = (int(v) for v in take(2))
    P = take(3 * N * F).reshape(3, N * F)
    T = take(3 * N * F).reshape(3, N * F)
    pa = []
    raw = []
    for f in range(F):
        Pf, Tf = P[:, f * N:(f + 1) * N], T[:, f * N:(f + 1) * N]
        s, R, t = similarity(Pf, Tf)
        pa.append(np.mean(np.linalg.norm(s * (R @ Pf) + t - Tf, axis=0)))
        raw.append(np.mean(np.linalg.norm(Pf - Tf, axis=0)))
    lines.append("%.17g %.17g" % (np.mean(pa), np.mean(raw)))
    open(path_out, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])

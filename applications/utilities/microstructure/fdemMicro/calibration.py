"""GBM calibration (issue 12; the report calibrated by trial and error,
4.2.2.3): the inter-grain joints' parameters that give a target Brazilian
peak load and elastic slope.

Two unknowns, x = (ln w, ln s):
- w, the penalty weakening: the inter-grain k_n = k_t = k_c (and the
  contact penalty) are the intra-grain penalty over w;
- s, the strength scale: the inter-grain f_t, c scaled by s (their ratio
  to the intra-grain values, the report's "same weakening", kept), G_I
  and G_II by s^2, which keeps the cohesive length E G / f_t^2: at a
  fixed stiffness the peak of a cohesive model then scales as s exactly
  (the stress field scales, the softening zone keeps its size).
Two targets, y = (ln slope, ln peak). The slope depends on w alone (it is
elastic); the peak on s (as s) and on w. Broyden's method on
F(x) = y(x) - y_target with the starting Jacobian of those dependences,
[[a, 0], [b, 1]] (a = d ln slope / d ln w, from ucsMicro's E against w
between 10 and 100: -0.7; b = 0), updated by Broyden's rank-one rule
after each run. Stops when both are within tol (relative).
"""
import math

from .errors import InputError, check_positive


def check_targets(peak, slope, tol, max_runs):
    check_positive('--target-peak', peak)
    check_positive('--target-slope', slope)
    if not (0 < tol < 1):
        raise InputError('--tolerance', tol, 'a relative tolerance in (0, 1)')
    if not (isinstance(max_runs, int) and max_runs >= 1):
        raise InputError('--max-runs', max_runs, 'a whole number >= 1')


def calibrate(model, peak, slope, w0=150.0, s0=1.0, tol=0.05, max_runs=8,
              a=-0.7, b=0.0, report=None):
    """Iterate model(w, s) -> (slope, peak) towards the targets.

    Returns (w, s, history, converged); history: one dict per run with w,
    s, slope, peak and their relative errors. report(row) is called after
    each run (the driver prints the table as it goes)."""
    check_targets(peak, slope, tol, max_runs)
    check_positive('--w0', w0)
    check_positive('--s0', s0)
    target = (math.log(slope), math.log(peak))
    x = [math.log(w0), math.log(s0)]
    J = [[a, 0.0], [b, 1.0]]
    history = []
    F_prev = x_prev = None
    for run in range(1, max_runs + 1):
        w, s = math.exp(x[0]), math.exp(x[1])
        K, P = model(w, s)
        if not (K > 0 and P > 0):
            raise RuntimeError(f'run {run} (w {w:.4g}, s {s:.4g}): slope {K}, peak {P}: '
                               'not a load curve to calibrate on')
        F = [math.log(K) - target[0], math.log(P) - target[1]]
        row = dict(run=run, w=w, s=s, slope=K, peak=P,
                   slopeError=K/slope - 1, peakError=P/peak - 1)
        history.append(row)
        if report:
            report(row)
        if abs(row['slopeError']) <= tol and abs(row['peakError']) <= tol:
            return w, s, history, True
        if F_prev is not None:
            # Broyden's good update: J += (dF - J dx) dx^T / |dx|^2
            dx = [x[0] - x_prev[0], x[1] - x_prev[1]]
            dF = [F[0] - F_prev[0], F[1] - F_prev[1]]
            n2 = dx[0]**2 + dx[1]**2
            if n2 > 0:
                r = [dF[i] - (J[i][0]*dx[0] + J[i][1]*dx[1]) for i in range(2)]
                for i in range(2):
                    for j in range(2):
                        J[i][j] += r[i]*dx[j]/n2
        det = J[0][0]*J[1][1] - J[0][1]*J[1][0]
        if abs(det) < 1e-12:
            raise RuntimeError(f'run {run}: the slope and the peak no longer tell w and s '
                               'apart (singular Jacobian)')
        step = [(J[1][1]*F[0] - J[0][1]*F[1])/det, (-J[1][0]*F[0] + J[0][0]*F[1])/det]
        # At most a factor e^1.5 a run in each unknown: the model is only
        # locally like its Jacobian
        step = [max(-1.5, min(1.5, v)) for v in step]
        x_prev, F_prev = list(x), F
        x = [x[0] - step[0], x[1] - step[1]]
    return math.exp(x_prev[0]), math.exp(x_prev[1]), history, False


def interGrain_entries(w, s, intraPenalty=415.5e9, ft=12e6, c=50e6, GI=36.3, GII=907.0):
    """The calibrated inter-grain entries, as an fdemProperties fragment."""
    k = intraPenalty/w
    return (f'// calibrated by calibrateGBM: weakening w = {w:.6g}, strength scale s = {s:.6g}\n'
            f'interGrain\n{{\n'
            f'    kn          {k:.6g};\n    kt          {k:.6g};\n    kc          {k:.6g};\n'
            f'    model       cohesive;\n    cohesiveCoeffs\n    {{\n'
            f'        ft          {ft*s:.6g};\n        c           {c*s:.6g};\n'
            f'        kMu         1.27;\n        GI          {GI*s*s:.6g};\n'
            f'        GII         {GII*s*s:.6g};\n        softening   munjiza;\n    }}\n}}\n'
            f'// the contact penalty: kc {k:.6g} (the inter-grain value, as Table 4)\n')

"""Section 6 of the work-precision report: the defaults it recommends, from
the curves of the sections before, against the filter's current defaults."""
from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter

import fvbench


def collapse(points):
    """Drop settings that cost more without being more accurate (the curve's
    dominated points): points are (setting, (time, error)), sorted by time."""
    out = []
    for setting, (t, e) in points:
        if not out or e < out[-1][1][1] * 0.999:
            out.append((setting, (t, e)))
    return out


TARGET = 1e-4  # max vertex error / seed radius a default should meet
CHORDAL_TARGET = 2e-2  # chordal error of S_N / seed radius


def run(report, adv, flows, refine, real, render):
    """Section 6, from the curves of sections 1 (adv, with its flows table),
    2 (refine: {case: (curves, radius)}, real: the combustor's result or None)
    and 4 (render: the best composite mode, None when not rendered)."""
    report.say("## 6. Recommended defaults")
    report.say()
    report.say("Integration: the accuracy target is a max vertex error of %g of the seed radius R "
               "(a seed 1000 pixels across is then off by a tenth of a pixel); the recommended "
               "setting is the cheapest that meets it on every flow of section 1 but ABC (chaotic: "
               "its error grows like e^(lambda t) and no fixed tolerance bounds it over long "
               "times). The knee of each flow's error-time curve (over the settings that are not "
               "dominated, the point farthest below the chord of the log-log curve: Kneedle) is "
               "given beside it. Refinement: the midpoint method that removes the vertex error at "
               "less than twice the time on the smooth flows without more than doubling the tets or "
               "reaching the vertex cap on the sampled CFD field; the thresholds with the fewest tets (Readvect, both flows "
               "of section 2) whose chordal error is at most %g R on each (a seed 100 pixels "
               "across is then off by about a pixel), the knees beside." % (TARGET, CHORDAL_TARGET))
    report.say()
    fv = vtkFlowVolumeFilter()
    rows = integration_rows(fv, adv, flows)
    if refine:
        rows += midpoint_rows(fv, refine, real)
        rows.append(threshold_row(fv, refine))
    if render is not None:
        rows.append(("compositing", "Exact", render, "the lowest error at every size, and the fastest"))
    report.table(("setting", "current default", "recommended", "knees / at the knee"), rows)
    report.note("- recommended settings (section 6): " + "; ".join(
        "%s: %s%s" % (r[0], r[2], "" if str(r[1]).split(":")[0] == r[2] else " (the default is %s)" % str(r[1]).split(":")[0])
        for r in rows))


def integration_rows(fv, adv, flows):
    """DOPRI5 tolerance and RK4 sub-steps: the cheapest setting meeting TARGET
    on every flow but ABC, the knee of each flow."""
    rows = []
    for method, label, current, cheaper in (
            ("FlowVolume DOPRI5", "DOPRI5 tolerance (Absolute = Relative)", fv.GetAbsoluteTolerance(),
             lambda a, b: a > b),
            ("FlowVolume RK4", "RK4 sub-steps per layer", fv.GetNumberOfSubSteps(), lambda a, b: a < b)):
        ok, knees = None, []
        settings = [p[3] for p in next(iter(adv.values()))[method]] if adv else []
        for setting in settings:
            good = all(next(p for p in curves[method] if p[3] == setting)[2] <= TARGET * flows[name]["radius"]
                       for name, curves in adv.items() if name != "abc")
            if good and (ok is None or cheaper(setting, ok)):
                ok = setting
        for name, curves in adv.items():
            pts = collapse(sorted(((p[3], (p[0], p[2])) for p in curves[method]), key=lambda kv: kv[1][0]))
            k = fvbench.knee([p[1][0] for p in pts], [p[1][1] for p in pts])
            knees.append(("%s %.0e" if "DOPRI5" in method else "%s %d") % (name, pts[k][0]))
        fmt = "%.0e" if "DOPRI5" in method else "%d"
        rows.append((label, fmt % current, fmt % ok if ok is not None else "none",
                     "knees: " + ", ".join(knees)))
    return rows


def midpoint_rows(fv, refine, real):
    """The midpoint method per flow at the default thresholds: Readvect where
    it removes the vertex error at less than twice the time, unless the
    sampled CFD field (real) doubles its tets or reaches the vertex cap."""
    rows = []
    dflt = (fv.GetMaximumAngle(), fv.GetMaximumEdgeLength())
    for cname, (curves, radius) in refine.items():
        est = [q for q in curves["Estimate"] if (q[3], q[4]) == dflt]
        rea = [q for q in curves["Readvect"] if (q[3], q[4]) == dflt]
        if est and rea:
            better = rea[0][5] < est[0][5] / 10 and rea[0][2] < 2 * est[0][2]
            if real and (real[1][0] > 2 * real[0][0] or real[1][2]["SplitsRefusedByCap"] > 0):
                better = False  # not on sampled data: see the combustor rows
            rows.append(("midpoints (%s, angle %g, length %g)" % (cname, dflt[0], dflt[1]),
                         ("Estimate", "Readvect")[fv.GetMidpointMethod()],
                         "Readvect" if better else "Estimate",
                         "vertex surface error %.1e R vs %.1e R, %.3f s vs %.3f s (Readvect vs Estimate)" % (
                             rea[0][5] / radius, est[0][5] / radius, rea[0][2], est[0][2])))
    return rows


def threshold_row(fv, refine):
    """Thresholds: the fewest tets (over both flows, Readvect) whose chordal
    error meets CHORDAL_TARGET on every flow; the knee of each flow beside."""
    dflt = (fv.GetMaximumAngle(), fv.GetMaximumEdgeLength())
    totals = {}
    for cname, (curves, radius) in refine.items():
        for q in curves["Readvect"]:
            t = totals.setdefault((q[3], q[4]), [0, True])
            t[0] += q[0]
            t[1] = t[1] and q[6] <= CHORDAL_TARGET * radius
    good = [k for k, v in totals.items() if v[1]]
    best_t = min(good, key=lambda k: totals[k][0]) if good else None
    knees = []
    for cname, (curves, radius) in refine.items():
        pts = collapse(sorted((((q[3], q[4]), (q[0], q[6] / radius)) for q in curves["Readvect"]),
                              key=lambda kv: kv[1][0]))
        k = fvbench.knee([p[1][0] for p in pts], [p[1][1] for p in pts])
        knees.append("%s %g, %g" % ((cname,) + pts[k][0]))
    return ("Maximum Angle, Maximum Edge Length", "%g, %g" % dflt,
            "%g, %g" % best_t if best_t else "none",
            "%s tets in all; knees: %s" % (totals[best_t][0] if best_t else "-", "; ".join(knees)))

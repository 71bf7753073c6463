"""OpenMDAO over lvmdo's coupled analysis: a design of experiments over the
article's hybrid design box, then a gradient-free optimization, each
recorded with OpenMDAO's case recorder.

    python python/examples/openmdao_doe.py [SAMPLES] [MAXITER] [OUT_DIR]

1. DOEDriver with a Latin hypercube of SAMPLES (default 16) points over the
   seven variables of the article's problem (lvmdo.openmdao.CoupledComp),
   recorded to OUT_DIR/doe_cases.sql.
2. ScipyOptimizeDriver (COBYLA, at most MAXITER iterations, default 30)
   maximising It/w0 with the problem's four constraints g <= 0, starting
   from the best DOE point, recorded to OUT_DIR/opt_cases.sql.

Finite differences through a 6-DOF flight cost eight evaluations a
gradient; COBYLA needs none.
"""

import sys
from pathlib import Path

import numpy as np
import openmdao.api as om

import lvmdo
from lvmdo.openmdao import CoupledComp

samples = int(sys.argv[1]) if len(sys.argv) > 1 else 16
maxiter = int(sys.argv[2]) if len(sys.argv) > 2 else 30
out = Path(sys.argv[3]) if len(sys.argv) > 3 else Path(".")
out.mkdir(parents=True, exist_ok=True)

analysis = lvmdo.CoupledAnalysis.minotaur_i(vehicle="article-table-2")


def problem(driver, recorder: Path) -> om.Problem:
    p = om.Problem(reports=False)
    p.model.add_subsystem("lv", CoupledComp(analysis=analysis), promotes=["*"])
    for name, unit, (lower, upper) in zip(analysis.variables, analysis.units, analysis.bounds):
        p.model.add_design_var(name, lower=lower, upper=upper, ref0=lower, ref=upper)  # scaled to [0, 1]
    p.model.add_objective("it_over_w0", scaler=-0.01)
    p.model.add_constraint("g", upper=0.0)
    p.driver = driver
    p.driver.recording_options["includes"] = ["*"]
    p.driver.add_recorder(om.SqliteRecorder(str(recorder)))
    p.setup()
    return p


# 1. The design of experiments.
doe = problem(om.DOEDriver(om.LatinHypercubeGenerator(samples=samples, seed=20245)), out / "doe_cases.sql")
doe.run_driver()
doe.cleanup()
cases = om.CaseReader(str(out / "doe_cases.sql")).get_cases("driver")
print(f"DOE: {len(cases)} cases recorded to {out / 'doe_cases.sql'}")
feasible = [c for c in cases if c.get_val("feasible")[0] == 1.0]
print(f"  feasible: {len(feasible)}")
best = min(cases, key=lambda c: (np.maximum(c.get_val("g"), 0.0).sum(), -c.get_val("it_over_w0")[0]))
print(f"  least violation: It/w0 {best.get_val('it_over_w0')[0]:.2f} s, g = {np.round(best.get_val('g'), 4)}")

# 2. The optimization from the best DOE point.
driver = om.ScipyOptimizeDriver(optimizer="COBYLA", maxiter=maxiter, tol=1e-6)
driver.opt_settings["rhobeg"] = 0.05  # first steps of 5 % of each variable's range
opt = problem(driver, out / "opt_cases.sql")
for name in analysis.variables:
    opt.set_val(name, best.get_val(name))
opt.run_driver()
print(
    f"COBYLA ({maxiter} iterations at most): It/w0 {opt.get_val('it_over_w0')[0]:.2f} s, "
    f"g = {np.round(opt.get_val('g'), 4)}, feasible {bool(opt.get_val('feasible')[0])}"
)
for name in analysis.variables:
    print(f"  {name} = {opt.get_val(name)[0]:.6g}")
opt.cleanup()
print(f"recorded to {out / 'opt_cases.sql'}")

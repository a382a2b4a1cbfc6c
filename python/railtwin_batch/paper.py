"""`validate-paper`: Section 5 of Wang, Mao & Hu (2015) through the packaged FMU.

Four cases: gamma = 0, 0.5, 1 for the failed fastener (FSF) at x = 65.2 m at 80 km/h, and the
62 km/h validation case (no failed fastener, rail displacement read at 65.2 m). The vehicle
runs 100 m from x_front = 0, from static equilibrium (docs/model.md, "The paper scenario").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional

from .fmu_runner import RunResult, RunSpec

FSF_X_M = 65.2
DISTANCE_M = 100.0


@dataclass(frozen=True)
class PaperCase:
    name: str
    gamma: Optional[float]  # None: no failed fastener
    speed_kmh: float

    def spec(self, run_id: int, step_s: float) -> RunSpec:
        failed = {} if self.gamma is None else {FSF_X_M: self.gamma}
        return RunSpec(
            run_id=run_id,
            speed_kmh=self.speed_kmh,
            failed_fasteners=failed,
            sensor_x_m=FSF_X_M,
            distance_m=DISTANCE_M,
            step_s=step_s,
            inputs={"case": self.name, "gamma": self.gamma, "failure_x_m": FSF_X_M},
        )


CASES = [
    PaperCase("gamma0_80kmh", 0.0, 80.0),
    PaperCase("gamma0.5_80kmh", 0.5, 80.0),
    PaperCase("gamma1_80kmh", 1.0, 80.0),
    PaperCase("validation_62kmh", None, 62.0),
]


# Where the reference numbers of the in-process model come from.
REFERENCE_SOURCE = ("`railtwin paper` (the in-process Rust model: dt 1e-4, the paper's mesh, "
                    "every step), as recorded in the README to 4 significant digits")


@dataclass(frozen=True)
class Check:
    """One number of the paper's Section 5 (the table of docs/model.md)."""

    quantity: str
    case: str
    column: str  # summary column of the run
    paper: float
    scale: float  # display factor (N -> kN, m -> mm)
    unit: str
    # Relative tolerance against the paper; None: reported only, not a pass criterion.
    rel_tol: Optional[float]
    # The in-process Rust model's number for it, in display units, as recorded (with the
    # digits it has: REFERENCE_SOURCE); shown when the bindings cannot compute it.
    reference: Optional[str] = None


CHECKS: List[Check] = [
    Check("F_w1 min, gamma 0", "gamma0_80kmh", "contact_force_w1_min_n", 67.52e3, 1e-3, "kN", 0.01, "67.68"),
    Check("F_w1 max, gamma 0", "gamma0_80kmh", "contact_force_w1_max_n", 69.76e3, 1e-3, "kN", 0.01, "69.56"),
    Check("F_w1 max, gamma 0.5", "gamma0.5_80kmh", "contact_force_w1_max_n", 70.15e3, 1e-3, "kN", 0.01, "69.87"),
    Check("F_w1 max, gamma 1", "gamma1_80kmh", "contact_force_w1_max_n", 70.71e3, 1e-3, "kN", 0.01, "70.39"),
    Check("u_FSF max, gamma 0", "gamma0_80kmh", "rail_u_fsf_max_m", 1.37e-3, 1e3, "mm", 0.01, "1.3735"),
    Check("u_FSF max, gamma 0.5", "gamma0.5_80kmh", "rail_u_fsf_max_m", 1.63e-3, 1e3, "mm", 0.01, "1.6331"),
    Check("u_FSF max, gamma 1", "gamma1_80kmh", "rail_u_fsf_max_m", 2.01e-3, 1e3, "mm", 0.01, "2.0128"),
]

# Acceleration ratios of Fig. 7 (max carbody acceleration over that at gamma = 0): reported
# with the absolute values, not a pass criterion (docs/model.md: the gamma = 0 baseline is a
# small ripple that depends on mesh and start-up).
ACC_RATIOS = {"gamma0.5_80kmh": 14.69, "gamma1_80kmh": 36.56}


@dataclass
class CheckResult:
    check: Check
    value: float  # display units
    rel_err: float  # against the paper
    passed: bool
    # the same number computed by this run in-process (the Python bindings), display units;
    # None when the bindings were not run
    in_process: Optional[float] = None


def evaluate(results: Dict[str, RunResult],
             in_process: Optional[Dict[str, RunResult]] = None) -> List[CheckResult]:
    """The checks of the paper against the FMU's runs (by case name); with ``in_process``
    (the same cases through the bindings), each check's in-process value."""
    out = []
    for c in CHECKS:
        r = results[c.case]
        v = float(r.row[c.column]) if r.ok else float("nan")
        rel = (v - c.paper) / c.paper
        passed = r.ok and (c.rel_tol is None or abs(rel) <= c.rel_tol)
        ip = None
        if in_process is not None:
            b = in_process[c.case]
            ip = (float(b.row[c.column]) if b.ok else float("nan")) * c.scale
        out.append(CheckResult(c, v * c.scale, rel, passed, ip))
    return out


def table_text(results: Dict[str, RunResult], checks: List[CheckResult]) -> str:
    """The table printed by validate-paper. The last column is the in-process model's: the
    bindings' numbers when this run computed them ("bindings"), else the recorded reference
    numbers with the digits they have ("reference*", REFERENCE_SOURCE)."""
    computed = any(cr.in_process is not None for cr in checks)
    head = "bindings" if computed else "reference*"
    lines = [
        f"{'quantity':<22} {'FMU':>10} {'paper':>10} {'diff':>8} {'tol':>6} {head:>11}  result",
    ]
    for cr in checks:
        c = cr.check
        if computed:
            ip = f"{cr.in_process:>11.4f}" if cr.in_process is not None else f"{'-':>11}"
        else:
            ip = f"{c.reference or '-':>11}"
        lines.append(
            f"{c.quantity:<22} {cr.value:>7.4f} {c.unit:<2} {c.paper * c.scale:>7.2f} {c.unit:<2}"
            f" {100 * cr.rel_err:>+7.2f}% {100 * c.rel_tol:>5.1f}% {ip}  "
            f"{'pass' if cr.passed else 'FAIL'}"
        )
    if computed:
        lines.append("(bindings: the same cases computed in-process by this run through the "
                     "Python bindings, railtwin.simulate, sampled at the same points)")
    else:
        lines.append(f"(* not computed by this run: {REFERENCE_SOURCE}; install the bindings, "
                     "pip install ./crates/railtwin-py, to compute them)")
    a0 = results["gamma0_80kmh"].row["carbody_acc_max_m_s2"]
    lines.append("")
    lines.append("carbody acceleration (Fig. 7; reported, not a pass criterion):")
    lines.append(f"  gamma 0  : max |a| = {a0:.5f} m/s^2")
    for name, paper_ratio in ACC_RATIOS.items():
        a = results[name].row["carbody_acc_max_m_s2"]
        lines.append(
            f"  {name.split('_')[0].replace('gamma', 'gamma '):<9}: max |a| = {a:.5f} m/s^2, "
            f"ratio to gamma 0 = {a / a0:.2f}x (paper {paper_ratio}x)"
        )
    v = results["validation_62kmh"].row
    lines.append(
        f"62 km/h validation case: max rail displacement at {FSF_X_M} m = "
        f"{1e3 * v['rail_u_fsf_max_m']:.4f} mm (Fig. 5; no paper number)"
    )
    for name, r in results.items():
        if not r.ok:
            lines.append(f"case {name}: {r.row['status']}: {r.row['message']}")
    return "\n".join(lines)

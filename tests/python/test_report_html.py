"""`railtwin compare-maps` and `railtwin report` on a synthetic 1 km line (fasteners.csv,
segments.csv and summary.json written here, so no fit is needed), the page opened in a
real headless browser (Debian's chromium): the DOM has the work list's rows and the plots,
the screenshot is not blank and shows the plots' colours.

The maps: 1667 fasteners at 0.6 m from x = 0.2 m, healthy support 1 +- 0.1 (the same
fasteners in both campaigns), stated std 0.02, three fasteners detected in the current map
(one of them already failed in the baseline), two more whose support dropped by 0.3 and
0.35 since the baseline without being detected. Every expected count follows from that.
"""

import csv
import json
import math
import pathlib
import random
import shutil
import struct
import subprocess
import tempfile
import zlib

import pytest

LS = 0.6
N = 1667
X0 = 0.2
DETECTED = {300: 1.0, 900: 0.8, 1400: 0.9}  # index: gamma in the current map
FAILED_BEFORE = 1400  # already failed in the baseline
DROPS = {500: 0.30, 1200: 0.35}  # undetected deteriorations (gamma since the baseline)


def _map(path: pathlib.Path, gammas: dict, detected: set, seed: int):
    rnd = random.Random(7)
    h = [rnd.gauss(1.0, 0.1) for _ in range(N)]  # the fasteners' own scatter
    noise = random.Random(seed)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["x_m", "segment", "support", "support_std", "gamma", "gamma_std",
                    "z", "p_fail", "detected"])
        for i in range(N):
            s = h[i] * (1 - gammas.get(i, 0.0)) + noise.gauss(0, 0.02)
            det = i in detected
            w.writerow([round(X0 + i * LS, 6), i // 84, s, 0.02, min(max(1 - s, 0), 1), 0.02,
                        -8.0 if det else noise.gauss(0, 1), 0.99 if det else 0.0,
                        "true" if det else "false"])


def _line_dir(d: pathlib.Path):
    cur = {**DETECTED, **DROPS}
    _map(d / "fasteners.csv", cur, set(DETECTED), 2)
    with open(d / "segments.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["segment", "core_from_m", "core_to_m", "fasteners", "detections",
                    "healthy_scatter", "z_threshold", "forward_runs", "sensitivity_columns",
                    "wall_s", "pilot", "error"])
        for k in range(20):
            n_det = sum(1 for i in DETECTED if i // 84 == k)
            w.writerow([k, k * 50.0, (k + 1) * 50.0, 84, n_det, 0.1, 3.3, 40, 90, 21.5,
                        "true" if k in (5, 14) else "false", ""])
    summary = {
        "length_m": 1000.0, "fasteners": N,
        "detections": [{"x_m": X0 + i * LS, "gamma": g, "gamma_std": 0.02}
                       for i, g in DETECTED.items()],
        "detections_per_100m": 0.3, "false_alarm_rate": 0.01,
        "nuisances": [{"name": "speed_kmh", "value": 79.6, "std": 0.1, "nominal": 80.0,
                       "unit": "km/h"},
                      {"name": "carbody_mass_kg", "value": 40100.0, "std": 300.0,
                       "nominal": 40000.0, "unit": "kg"}],
        "pilot_segments": [5, 14], "segments": 20, "failed_segments": 0,
        "forward_runs": 800, "sensitivity_columns": 1800, "wall_s": 430.0, "warnings": [],
    }
    (d / "summary.json").write_text(json.dumps(summary, indent=2))


@pytest.fixture(scope="module")
def maps(tmp_path_factory):
    d = tmp_path_factory.mktemp("maps")
    _map(d / "base" / "fasteners.csv", {FAILED_BEFORE: 0.9}, {FAILED_BEFORE}, 1)
    _line_dir(d / "cur")
    return d


@pytest.fixture(scope="module")
def compared(maps, railtwin_cli):
    out = maps / "cmp"
    r = subprocess.run([railtwin_cli, "compare-maps", "--baseline", str(maps / "base"),
                        "--current", str(maps / "cur"), "--out", str(out),
                        "--campaign", "2026-12", "--line-origin-m", "0.2",
                        "--chainage-offset-m", "12000"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_compare_maps_finds_the_drops_and_lists_the_work(compared):
    changes = _rows(compared / "changes.csv")
    assert len(changes) == N
    det = [i for i, r in enumerate(changes) if r["deteriorated"] == "true"]
    # The two undetected drops, the fastener at 300 (healthy before, gamma 1 now) and the
    # one at 900 (gamma 0.8): the one at 1400 was failed already and changed little.
    assert det == sorted([*DROPS, 300, 900])
    work = _rows(compared / "worklist.csv")
    assert [int(r["fastener"]) for r in work[:3]] == [300, 1400, 900]  # P = 0.99, by gamma
    assert [r["reason"] for r in work] == ["failed, deteriorated", "failed",
                                           "failed, deteriorated", "deteriorated",
                                           "deteriorated"]
    assert {int(r["fastener"]) for r in work[3:]} == set(DROPS)
    assert work[0]["chainage"] == "12+180.0"  # 12000 + 300 x 0.6
    assert all(r["first_seen"] == "2026-12" for r in work)
    cmp = json.loads((compared / "comparison.json").read_text())
    assert cmp["deteriorated"] == 4 and cmp["matched"] == N


def test_outputs_load_into_pandas(compared):
    pd = pytest.importorskip("pandas")
    ch = pd.read_csv(compared / "changes.csv")
    assert ch["deteriorated"].dtype == bool and ch["change"].dtype == float
    wl = pd.read_csv(compared / "worklist.csv")
    assert list(wl["rank"]) == [1, 2, 3, 4, 5]
    assert wl["chainage"][0] == "12+180.0" and wl["change_z"].dtype == float


def test_report_without_baseline_and_first_seen_kept(maps, compared, railtwin_cli, tmp_path):
    page, wl = tmp_path / "r.html", tmp_path / "w.csv"
    r = subprocess.run([railtwin_cli, "report", "--line", str(maps / "cur"), "--out", str(page),
                        "--worklist", str(wl), "--campaign", "2027-06",
                        "--baseline-worklist", str(compared / "worklist.csv")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    work = _rows(wl)
    assert sorted(int(r["fastener"]) for r in work) == sorted(int(round((X0 + i * LS) / LS))
                                                               for i in DETECTED)
    assert all(r["change"] == "" and r["change_z"] == "" for r in work)
    assert all(r["first_seen"] == "2026-12" for r in work)  # on the previous list already
    assert page.read_text().count('<tr class="work-item') == len(DETECTED)


@pytest.mark.parametrize("args,needle", [
    (["--baseline", "nowhere", "--current", "{cur}"], "--baseline: nowhere: no such file"),
    (["--baseline", "{cur}", "--current", "{cur}", "--false-alarm-per-km", "2"],
     "--false-alarm-per-km: 2 is not a probability"),
    (["--baseline", "{bad}", "--current", "{cur}"], "line 3, column 'support': 'x'"),
])
def test_bad_input_exits_2(maps, railtwin_cli, tmp_path, args, needle):
    bad = tmp_path / "bad.csv"
    bad.write_text("x_m,segment,support,support_std,gamma,gamma_std,z,p_fail,detected\n"
                   "0,0,1,0.1,0,0.1,0,0,false\n0.6,0,x,0.1,0,0.1,0,0,false\n")
    args = [a.format(cur=maps / "cur", bad=bad) for a in args]
    r = subprocess.run([railtwin_cli, "compare-maps", *args, "--out", str(tmp_path / "o")],
                       capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert needle in r.stderr


# --- the page in a browser -------------------------------------------------------------


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        exe = shutil.which(name)
        if exe:
            return exe
    pytest.skip("no chromium on PATH (apt-get install -y chromium as root)")


def _browser(exe, *args):
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
             "--disable-component-update", "--disable-sync", "--no-first-run",
             f"--user-data-dir={tempfile.mkdtemp()}"]
    try:
        r = subprocess.run([exe, *flags, *args], capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as e:
        pytest.skip(f"chromium cannot run here: {e}")
    if r.returncode != 0:
        pytest.skip(f"chromium cannot run here (exit {r.returncode}): {r.stderr[-300:]}")
    return r


def _png_pixels(path):
    """RGB pixels of an 8-bit, non-interlaced PNG (what chromium writes)."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, inter = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and inter == 0 and ctype in (2, 6)
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    prev = bytearray(stride)
    pixels = []
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        pixels.extend(tuple(line[i:i + 3]) for i in range(0, stride, bpp))
        prev = line
    return w, h, pixels


def test_page_in_headless_chromium(compared, tmp_path):
    exe = _chromium()
    page = compared / "report.html"
    html = page.read_text()
    assert "http://" not in html.replace('xmlns="http://www.w3.org/2000/svg"', "")
    assert "https://" not in html
    dom = _browser(exe, "--dump-dom", page.as_uri()).stdout
    work = _rows(compared / "worklist.csv")
    assert dom.count('<tr class="work-item') == len(work) == 5
    for r in work:
        assert f"<td>{r['chainage']}</td>" in dom
    for plot in ('id="support-overview"', 'id="change-overview"', 'id="zoom-1"',
                 'class="support"', 'class="band"', 'class="threshold"'):
        assert plot in dom, plot
    # A red circle per detection in the overview (and in the zooms), the segments and the
    # nuisances as tables.
    assert dom.count('class="detection"') >= len(DETECTED)
    assert dom.count('<tr class="segment">') == 20
    assert "speed_kmh" in dom and "carbody_mass_kg" in dom

    shot = tmp_path / "report.png"
    _browser(exe, f"--screenshot={shot}", "--window-size=1200,2000", page.as_uri())
    w, h, px = _png_pixels(shot)
    assert (w, h) == (1200, 2000)
    grey = [sum(p) / 3 for p in px[::7]]
    mean = sum(grey) / len(grey)
    var = sum((g - mean) ** 2 for g in grey) / len(grey)
    assert var > 100, f"blank screenshot: grey variance {var:.1f}"

    def near(c, tol=40):
        return sum(1 for p in px if all(abs(p[k] - c[k]) <= tol for k in range(3)))
    assert near((0x1f, 0x77, 0xb4)) > 500, "the support's blue is missing"
    assert near((0xd6, 0x27, 0x28)) > 50, "the detections' red is missing"
    assert near((0xff, 0x7f, 0x0e)) > 50, "the deteriorations' orange is missing"


def test_report_with_baseline_gives_the_compare_maps_work_list(maps, compared, railtwin_cli,
                                                              tmp_path):
    wl = tmp_path / "w.csv"
    r = subprocess.run([railtwin_cli, "report", "--line", str(maps / "cur"),
                        "--baseline", str(maps / "base" / "fasteners.csv"),
                        "--out", str(tmp_path / "r.html"), "--worklist", str(wl),
                        "--campaign", "2026-12", "--line-origin-m", "0.2",
                        "--chainage-offset-m", "12000"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "4 deteriorated" in r.stdout
    assert wl.read_text() == (compared / "worklist.csv").read_text()

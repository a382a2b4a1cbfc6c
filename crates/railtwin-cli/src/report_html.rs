//! report.html: one self-contained page per campaign (no network: inline CSS, the plots as
//! inline SVG drawn here): the support along the line and a zoom on each work item, the
//! changes since the baseline, the work list, each segment's fit (segments.csv), the pass's
//! nuisances and the run's settings (summary.json).

use std::fmt::Write as _;
use std::path::Path;

use railtwin_identify::monitor::{format_chainage, Chainage, Comparison, FastenerMap, WorkItem};

use crate::CliError;

/// Colours of the plots (the browser test looks for the first two).
pub const SUPPORT_COLOUR: &str = "#1f77b4";
pub const DETECTION_COLOUR: &str = "#d62728";
const BAND_COLOUR: &str = "#c6dbef";
const DETERIORATED_COLOUR: &str = "#ff7f0e";
const BASELINE_COLOUR: &str = "#7f7f7f";

/// What the page shows.
pub struct ReportInput<'a> {
    /// The campaign's label (may be empty).
    pub campaign: &'a str,
    /// The line's result directory (segments.csv and summary.json are read from it if there).
    pub line_dir: Option<&'a Path>,
    pub current: &'a FastenerMap,
    pub comparison: Option<&'a Comparison>,
    pub worklist: &'a [WorkItem],
    pub chainage: Chainage,
    /// The report's own settings (option, value), shown with the run's.
    pub settings: Vec<(String, String)>,
}

/// HTML-escapes `s`.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!("{v:.digits$}")
    } else {
        String::new()
    }
}

/// A step of 1, 2 or 5 x 10^k giving about `n` ticks over `span`.
fn nice_step(span: f64, n: f64) -> f64 {
    let raw = (span / n).max(1e-12);
    let p = 10f64.powf(raw.log10().floor());
    let f = raw / p;
    p * if f < 1.5 {
        1.0
    } else if f < 3.5 {
        2.0
    } else if f < 7.5 {
        5.0
    } else {
        10.0
    }
}

/// A plot's frame: maps data to pixels.
struct Frame {
    w: f64,
    h: f64,
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Frame {
    fn px(&self, x: f64) -> f64 {
        self.left + (x - self.x0) / (self.x1 - self.x0) * (self.w - self.left - self.right)
    }
    fn py(&self, y: f64) -> f64 {
        let y = y.clamp(self.y0, self.y1);
        self.h
            - self.bottom
            - (y - self.y0) / (self.y1 - self.y0) * (self.h - self.top - self.bottom)
    }

    /// The axes, grid, tick labels (x at round chainages, `chainage = x + shift`, written
    /// km+m) and axis titles.
    fn axes(&self, out: &mut String, xtitle: &str, ytitle: &str, shift: f64) {
        let (l, r, t, b) = (
            self.left,
            self.w - self.right,
            self.top,
            self.h - self.bottom,
        );
        let _ = write!(
            out,
            r##"<rect x="{l:.1}" y="{t:.1}" width="{:.1}" height="{:.1}" fill="#ffffff" stroke="#444" stroke-width="1"/>"##,
            r - l,
            b - t
        );
        let n_ticks = ((r - l) / 110.0).clamp(2.0, 10.0);
        let xs = nice_step(self.x1 - self.x0, n_ticks);
        let mut k = ((self.x0 + shift) / xs).ceil();
        while k * xs - shift <= self.x1 + 1e-9 {
            let c = k * xs;
            let p = self.px(c - shift);
            let mut label = format_chainage(c);
            if xs >= 1.0 {
                label.truncate(label.len() - 2);
            }
            let _ = write!(
                out,
                r##"<line x1="{p:.1}" y1="{t:.1}" x2="{p:.1}" y2="{b:.1}" stroke="#e5e5e5"/><text x="{p:.1}" y="{:.1}" text-anchor="middle" class="tick">{}</text>"##,
                b + 14.0,
                esc(&label)
            );
            k += 1.0;
        }
        let ys = nice_step(self.y1 - self.y0, 5.0);
        let mut y = (self.y0 / ys).ceil() * ys;
        while y <= self.y1 + 1e-9 {
            let p = self.py(y);
            let _ = write!(
                out,
                r##"<line x1="{l:.1}" y1="{p:.1}" x2="{r:.1}" y2="{p:.1}" stroke="#e5e5e5"/><text x="{:.1}" y="{:.1}" text-anchor="end" class="tick">{}</text>"##,
                l - 4.0,
                p + 4.0,
                num(
                    if y.abs() < 1e-9 { 0.0 } else { y },
                    if ys < 0.1 { 2 } else { 1 }
                )
            );
            y += ys;
        }
        let _ = write!(
            out,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" class="axis">{}</text><text transform="translate(14,{:.1}) rotate(-90)" text-anchor="middle" class="axis">{}</text>"#,
            0.5 * (l + r),
            self.h - 4.0,
            esc(xtitle),
            0.5 * (t + b),
            esc(ytitle)
        );
    }
}

/// Indices of `xs` (sorted) kept for a polyline of at most ~`max` points: the whole range
/// in buckets, each bucket's lowest and highest `ys`.
fn thin(ys: &[f64], max: usize) -> Vec<usize> {
    if ys.len() <= max {
        return (0..ys.len()).collect();
    }
    let per = ys.len().div_ceil(max / 2);
    let mut out = Vec::new();
    for start in (0..ys.len()).step_by(per) {
        let end = (start + per).min(ys.len());
        let (mut lo, mut hi) = (start, start);
        for i in start..end {
            if ys[i] < ys[lo] {
                lo = i;
            }
            if ys[i] > ys[hi] {
                hi = i;
            }
        }
        out.push(lo.min(hi));
        if lo != hi {
            out.push(lo.max(hi));
        }
    }
    out
}

/// The support along [x0, x1] (model m; labelled in chainage): its +-2 std band, the
/// baseline's support (grey) with a comparison, the detections (red circles) and the
/// deteriorations (orange triangles).
fn support_svg(id: &str, input: &ReportInput, x0: f64, x1: f64, w: f64, h: f64) -> String {
    let fs: Vec<_> = input
        .current
        .fasteners
        .iter()
        .filter(|f| f.x_m >= x0 && f.x_m <= x1 && f.support.is_finite())
        .collect();
    let ymax = fs
        .iter()
        .map(|f| f.support + 2.0 * f.support_std.max(0.0))
        .fold(1.2f64, f64::max)
        .min(2.5);
    let fr = Frame {
        w,
        h,
        left: 52.0,
        right: 24.0,
        top: 10.0,
        bottom: 36.0,
        x0,
        x1: if x1 > x0 { x1 } else { x0 + 1.0 },
        y0: 0.0,
        y1: ymax,
    };
    let shift = input.chainage.chainage_offset_m - input.chainage.line_origin_m;
    let mut out = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" class="plot" id="{id}" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    fr.axes(&mut out, "chainage (km+m)", "support (1 = nominal)", shift);
    let idx = thin(&fs.iter().map(|f| f.support).collect::<Vec<_>>(), 3000);
    // Band.
    let mut band = String::new();
    for &i in &idx {
        let f = fs[i];
        let s = f.support_std.max(0.0);
        let _ = write!(
            band,
            "{:.1},{:.1} ",
            fr.px(f.x_m),
            fr.py(f.support + 2.0 * s)
        );
    }
    for &i in idx.iter().rev() {
        let f = fs[i];
        let s = f.support_std.max(0.0);
        let _ = write!(
            band,
            "{:.1},{:.1} ",
            fr.px(f.x_m),
            fr.py(f.support - 2.0 * s)
        );
    }
    let _ = write!(
        out,
        r#"<polygon class="band" points="{band}" fill="{BAND_COLOUR}" stroke="none"/>"#
    );
    if let Some(c) = input.comparison {
        let cs: Vec<_> = c
            .changes
            .iter()
            .filter(|c| c.x_m >= x0 && c.x_m <= x1 && c.support_baseline.is_finite())
            .collect();
        let idx = thin(
            &cs.iter().map(|c| c.support_baseline).collect::<Vec<_>>(),
            3000,
        );
        let pts: String = idx
            .iter()
            .map(|&i| {
                format!(
                    "{:.1},{:.1} ",
                    fr.px(cs[i].x_m),
                    fr.py(cs[i].support_baseline)
                )
            })
            .collect();
        let _ = write!(
            out,
            r#"<polyline class="baseline" points="{pts}" fill="none" stroke="{BASELINE_COLOUR}" stroke-width="1" stroke-dasharray="3,2"/>"#
        );
    }
    let pts: String = idx
        .iter()
        .map(|&i| format!("{:.1},{:.1} ", fr.px(fs[i].x_m), fr.py(fs[i].support)))
        .collect();
    let _ = write!(
        out,
        r#"<polyline class="support" points="{pts}" fill="none" stroke="{SUPPORT_COLOUR}" stroke-width="1.5"/>"#
    );
    let _ = write!(
        out,
        r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#444" stroke-dasharray="4,3" stroke-width="0.8"/>"##,
        fr.px(fr.x0),
        fr.px(fr.x1),
        y = fr.py(1.0)
    );
    for w in input.worklist.iter().filter(|w| w.x_m >= x0 && w.x_m <= x1) {
        let (x, y) = (fr.px(w.x_m), fr.py(w.support));
        if w.deteriorated {
            let _ = write!(
                out,
                r##"<polygon class="deterioration" points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="{DETERIORATED_COLOUR}" stroke="#000" stroke-width="0.5"><title>deteriorated at {}</title></polygon>"##,
                x,
                y + 7.0,
                x - 6.0,
                y - 4.0,
                x + 6.0,
                y - 4.0,
                esc(&w.chainage)
            );
        }
        if w.detected {
            let _ = write!(
                out,
                r##"<circle class="detection" cx="{x:.1}" cy="{y:.1}" r="5" fill="{DETECTION_COLOUR}" stroke="#000" stroke-width="0.5"><title>detected at {}: gamma {}</title></circle>"##,
                esc(&w.chainage),
                num(w.gamma, 2)
            );
        }
    }
    out.push_str("</svg>");
    out
}

/// The change along the line with the threshold of the test (median - z_threshold std).
fn change_svg(c: &Comparison, input: &ReportInput, w: f64, h: f64) -> String {
    let cs: Vec<_> = c.changes.iter().filter(|c| c.change.is_finite()).collect();
    let (x0, x1) = (
        cs.first().map_or(0.0, |c| c.x_m),
        cs.last().map_or(1.0, |c| c.x_m),
    );
    let lo = cs
        .iter()
        .map(|c| c.change)
        .fold(-0.5f64, f64::min)
        .max(-1.5);
    let hi = cs.iter().map(|c| c.change).fold(0.3f64, f64::max).min(1.5);
    let fr = Frame {
        w,
        h,
        left: 52.0,
        right: 24.0,
        top: 10.0,
        bottom: 36.0,
        x0,
        x1: if x1 > x0 { x1 } else { x0 + 1.0 },
        y0: lo,
        y1: hi,
    };
    let shift = input.chainage.chainage_offset_m - input.chainage.line_origin_m;
    let mut out = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" class="plot" id="change-overview" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    fr.axes(
        &mut out,
        "chainage (km+m)",
        "support change (current - baseline)",
        shift,
    );
    let idx = thin(&cs.iter().map(|c| c.change).collect::<Vec<_>>(), 3000);
    let pts: String = idx
        .iter()
        .map(|&i| format!("{:.1},{:.1} ", fr.px(cs[i].x_m), fr.py(cs[i].change)))
        .collect();
    let _ = write!(
        out,
        r#"<polyline class="change" points="{pts}" fill="none" stroke="{SUPPORT_COLOUR}" stroke-width="1"/>"#
    );
    let thr: String = idx
        .iter()
        .map(|&i| {
            format!(
                "{:.1},{:.1} ",
                fr.px(cs[i].x_m),
                fr.py(c.median_change - c.z_threshold * cs[i].change_std)
            )
        })
        .collect();
    let _ = write!(
        out,
        r##"<polyline class="threshold" points="{thr}" fill="none" stroke="#444" stroke-dasharray="4,3" stroke-width="1"/>"##
    );
    for d in cs.iter().filter(|c| c.deteriorated) {
        let _ = write!(
            out,
            r##"<circle class="deterioration" cx="{:.1}" cy="{:.1}" r="5" fill="{DETERIORATED_COLOUR}" stroke="#000" stroke-width="0.5"><title>z = {}</title></circle>"##,
            fr.px(d.x_m),
            fr.py(d.change),
            num(d.z, 1)
        );
    }
    out.push_str("</svg>");
    out
}

/// A CSV file as (header, rows), or None if it is not there.
/// A table: its header and rows.
type Table = (Vec<String>, Vec<Vec<String>>);

fn read_table(path: &Path) -> Result<Option<Table>, CliError> {
    if !path.is_file() {
        return Ok(None);
    }
    let mut rdr = csv::Reader::from_path(path).map_err(|e| CliError::BadFile {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let head: Vec<String> = rdr
        .headers()
        .map_err(|e| CliError::BadFile {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?
        .iter()
        .map(String::from)
        .collect();
    let mut rows = Vec::new();
    for r in rdr.records() {
        let r = r.map_err(|e| CliError::BadFile {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        rows.push(r.iter().map(String::from).collect());
    }
    Ok(Some((head, rows)))
}

fn table(id: &str, head: &[String], rows: &[Vec<String>], row_class: &str) -> String {
    let mut out = format!(r#"<table id="{id}"><thead><tr>"#);
    for h in head {
        let _ = write!(out, "<th>{}</th>", esc(h));
    }
    out.push_str("</tr></thead><tbody>");
    for r in rows {
        let _ = write!(out, r#"<tr class="{row_class}">"#);
        for v in r {
            let _ = write!(out, "<td>{}</td>", esc(v));
        }
        out.push_str("</tr>");
    }
    out.push_str("</tbody></table>");
    out
}

fn json_scalar(v: &serde_json::Value) -> Option<String> {
    match v {
        serde_json::Value::Number(n) => Some(n.to_string()),
        serde_json::Value::String(s) => Some(s.clone()),
        serde_json::Value::Bool(b) => Some(b.to_string()),
        serde_json::Value::Null => Some(String::new()),
        _ => None,
    }
}

const CSS: &str = "body{font-family:DejaVu Sans,Arial,sans-serif;margin:24px;color:#222;max-width:1150px}\
h1{font-size:22px;margin-bottom:4px}h2{font-size:17px;border-bottom:1px solid #ccc;padding-bottom:3px;margin-top:28px}\
table{border-collapse:collapse;font-size:12px;margin:8px 0}th,td{border:1px solid #ccc;padding:3px 6px;text-align:right}\
th{background:#f0f0f0}td:first-child,th:first-child{text-align:left}tr.failed td{background:#fde0e0}\
tr.deteriorated td{background:#fff0dc}.tick{font-size:10px;fill:#333}.axis{font-size:11px;fill:#222}\
.zooms{display:flex;flex-wrap:wrap;gap:8px}.zoom{border:1px solid #ddd;padding:4px}.zoom p{margin:2px 0;font-size:12px}\
.stats span{display:inline-block;margin-right:18px;font-size:14px}.legend span{margin-right:14px;font-size:12px}\
.warn{color:#a33}";

/// The page.
pub fn render(input: &ReportInput) -> Result<String, CliError> {
    let cur = input.current;
    let (x0, x1) = (
        cur.fasteners.first().map_or(0.0, |f| f.x_m),
        cur.fasteners.last().map_or(0.0, |f| f.x_m),
    );
    let n_det = cur.fasteners.iter().filter(|f| f.detected).count();
    let summary: Option<serde_json::Value> = match input.line_dir.map(|d| d.join("summary.json")) {
        Some(p) if p.is_file() => {
            let text = std::fs::read_to_string(&p).map_err(|e| CliError::io(&p, e))?;
            Some(serde_json::from_str(&text).map_err(|e| CliError::BadFile {
                path: p.clone(),
                message: format!("line {}, column {}: {e}", e.line(), e.column()),
            })?)
        }
        _ => None,
    };
    let segments = match input.line_dir {
        Some(d) => read_table(&d.join("segments.csv"))?,
        None => None,
    };
    let title = if input.campaign.is_empty() {
        "Fastener map".to_string()
    } else {
        format!("Fastener map, campaign {}", input.campaign)
    };
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{CSS}</style></head><body>",
        esc(&title)
    );
    let _ = write!(
        h,
        "<h1>{}</h1><p>{} — chainage {} to {} ({} fasteners at {} m spacing)</p>",
        esc(&title),
        esc(&cur.path.display().to_string()),
        esc(&format_chainage(input.chainage.of(x0))),
        esc(&format_chainage(input.chainage.of(x1))),
        cur.fasteners.len(),
        num(cur.spacing_m, 3)
    );
    let _ = write!(
        h,
        "<div class=\"stats\"><span>length <b>{} m</b></span><span>detected <b id=\"n-detected\">{n_det}</b></span>",
        num(x1 - x0 + cur.spacing_m, 1)
    );
    if let Some(c) = input.comparison {
        let _ = write!(
            h,
            "<span>deteriorated since the baseline <b id=\"n-deteriorated\">{}</b></span>",
            c.deteriorated
        );
    }
    let _ = write!(
        h,
        "<span>work items <b id=\"n-work\">{}</b></span></div>",
        input.worklist.len()
    );

    // Support along the line.
    h.push_str("<h2>Support along the line</h2><div class=\"legend\">");
    let _ = write!(
        h,
        "<span style=\"color:{SUPPORT_COLOUR}\">&#9473; support</span><span style=\"color:#6a9fcf\">&#9608; &plusmn;2 std</span><span style=\"color:{DETECTION_COLOUR}\">&#9679; detected</span>"
    );
    if input.comparison.is_some() {
        let _ = write!(
            h,
            "<span style=\"color:{BASELINE_COLOUR}\">&#9476; baseline</span><span style=\"color:{DETERIORATED_COLOUR}\">&#9660; deteriorated</span>"
        );
    }
    h.push_str("</div>");
    h.push_str(&support_svg(
        "support-overview",
        input,
        x0,
        x1,
        1100.0,
        300.0,
    ));
    // Panels of at most 500 m for longer lines.
    let len = x1 - x0;
    if len > 600.0 {
        let n = (len / 500.0).ceil() as usize;
        let step = len / n as f64;
        h.push_str("<h2>Support, panel by panel</h2>");
        for k in 0..n {
            let a = x0 + k as f64 * step;
            h.push_str(&support_svg(
                &format!("support-panel-{k}"),
                input,
                a,
                a + step,
                1100.0,
                200.0,
            ));
        }
    }
    // Zooms on the work items.
    if !input.worklist.is_empty() {
        let shown = input.worklist.len().min(24);
        let _ = write!(
            h,
            "<h2>Work items, within 15 m (the first {shown} of {})</h2><div class=\"zooms\">",
            input.worklist.len()
        );
        for w in &input.worklist[..shown] {
            let _ = write!(
                h,
                "<div class=\"zoom\"><p><b>#{} {}</b> {}: support {} &plusmn; {}</p>",
                w.rank,
                esc(&w.chainage),
                esc(&w.reason),
                num(w.support, 2),
                num(w.support_std, 2)
            );
            h.push_str(&support_svg(
                &format!("zoom-{}", w.rank),
                input,
                w.x_m - 15.0,
                w.x_m + 15.0,
                360.0,
                200.0,
            ));
            h.push_str("</div>");
        }
        h.push_str("</div>");
    }

    // Changes.
    if let Some(c) = input.comparison {
        h.push_str("<h2>Changes since the baseline</h2>");
        let _ = write!(
            h,
            "<p>Baseline {}. Change = current - baseline support; its std sqrt(s_b&sup2; + s_c&sup2; + s_model&sup2;) with s_model = {} (robust spread of the changes {}, median stated std {}); median change {} removed. One-sided test at {} false alarms per km: {} fasteners per km, &alpha; = {:.3e} per fastener, threshold z &le; -{}. {} matched, {} in the baseline only, {} in the current map only.</p>",
            esc(&c.baseline.display().to_string()),
            num(c.s_model, 4),
            num(c.robust_spread, 4),
            num(c.median_stated_std, 4),
            num(c.median_change, 4),
            c.settings.false_alarm_per_km,
            num(c.fasteners_per_km, 1),
            c.alpha_per_fastener,
            num(c.z_threshold, 2),
            c.matched,
            c.baseline_only,
            c.current_only
        );
        h.push_str(&change_svg(c, input, 1100.0, 260.0));
        for w in &c.warnings {
            let _ = write!(h, "<p class=\"warn\">{}</p>", esc(w));
        }
    }

    // Work list.
    h.push_str("<h2>Work list</h2><p>By urgency: failed (detected in this campaign) first, by P(failed) then gamma; then deteriorated since the baseline, by z (most negative first). Support 1 = nominal; gamma 0 = healthy, 1 = no support.</p>");
    let head: Vec<String> = [
        "rank",
        "reason",
        "chainage (km+m)",
        "x (m)",
        "fastener",
        "support",
        "support std",
        "gamma",
        "gamma std",
        "P(failed)",
        "change",
        "change z",
        "first seen",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let _ = write!(h, r#"<table id="worklist"><thead><tr>"#);
    for c in &head {
        let _ = write!(h, "<th>{}</th>", esc(c));
    }
    h.push_str("</tr></thead><tbody>");
    for w in input.worklist {
        let class = if w.detected {
            "work-item failed"
        } else {
            "work-item deteriorated"
        };
        let cells = [
            w.rank.to_string(),
            w.reason.clone(),
            w.chainage.clone(),
            num(w.x_m, 1),
            w.fastener.to_string(),
            num(w.support, 3),
            num(w.support_std, 3),
            num(w.gamma, 3),
            num(w.gamma_std, 3),
            num(w.p_fail, 3),
            num(w.change, 3),
            num(w.change_z, 1),
            w.first_seen.clone(),
        ];
        let _ = write!(h, r#"<tr class="{class}">"#);
        for v in cells {
            let _ = write!(h, "<td>{}</td>", esc(&v));
        }
        h.push_str("</tr>");
    }
    h.push_str("</tbody></table>");
    if input.worklist.is_empty() {
        h.push_str("<p>Nothing to do: no fastener detected or deteriorated.</p>");
    }

    // Segments.
    if let Some((head, rows)) = &segments {
        h.push_str("<h2>Segments: fit quality</h2><p>From segments.csv: each segment's core (m), detections, healthy spread of support, test threshold, forward runs and wall time (s), whether the model explains its data and whether its detections hold (model_explains_data, detections_reliable); a failed segment's error in its last column (its fasteners are missing from the map).</p>");
        h.push_str(&table("segments", head, rows, "segment"));
    }
    // Nuisances and the run's settings.
    if let Some(s) = &summary {
        if let Some(ns) = s.get("nuisances").and_then(|n| n.as_array()) {
            h.push_str("<h2>The pass's nuisances</h2>");
            let head: Vec<String> = ["name", "value", "std", "nominal", "unit"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            let rows: Vec<Vec<String>> = ns
                .iter()
                .map(|n| {
                    head.iter()
                        .map(|k| n.get(k).and_then(json_scalar).unwrap_or_default())
                        .collect()
                })
                .collect();
            if rows.is_empty() {
                h.push_str("<p>None estimated: the stated values were used.</p>");
            } else {
                h.push_str(&table("nuisances", &head, &rows, "nuisance"));
            }
        }
    }
    h.push_str("<h2>Settings</h2>");
    let mut rows: Vec<Vec<String>> = input
        .settings
        .iter()
        .map(|(k, v)| vec![k.clone(), v.clone()])
        .collect();
    if let Some(serde_json::Value::Object(m)) = &summary {
        for (k, v) in m {
            if let Some(s) = json_scalar(v) {
                rows.push(vec![format!("summary.json: {k}"), s]);
            } else if let Some(a) = v.as_array() {
                if !a.is_empty() && a.iter().all(|x| json_scalar(x).is_some()) && k != "warnings" {
                    let s: Vec<String> = a.iter().filter_map(json_scalar).collect();
                    rows.push(vec![format!("summary.json: {k}"), s.join(", ")]);
                }
            }
        }
    }
    h.push_str(&table(
        "settings",
        &["setting".to_string(), "value".to_string()],
        &rows,
        "setting",
    ));
    if let Some(ws) = summary
        .as_ref()
        .and_then(|s| s.get("warnings"))
        .and_then(|w| w.as_array())
    {
        for w in ws.iter().filter_map(|w| w.as_str()) {
            let _ = write!(h, "<p class=\"warn\">{}</p>", esc(w));
        }
    }
    h.push_str("</body></html>\n");
    Ok(h)
}

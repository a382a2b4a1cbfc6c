//! PNG line charts (plotters) of a run's traces, and the traces themselves: decimated copies
//! of the plotted quantities that keep each bucket's minimum and maximum, so peaks survive
//! and memory stays bounded (a few thousand points per curve whatever the run length).

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use crate::atomic_file;
use crate::sample::Sample;
use crate::CliError;

/// Points kept per curve, about (two per bucket).
const TARGET_POINTS: u64 = 4000;

/// A curve decimated by min/max buckets: of every `bucket` consecutive points, the lowest
/// and the highest are kept, in their original order.
#[derive(Debug, Clone)]
pub struct Envelope {
    bucket: u64,
    count: u64,
    lo: (f64, f64),
    hi: (f64, f64),
    points: Vec<(f64, f64)>,
}

impl Envelope {
    /// A curve expected to receive about `n_points` points.
    pub fn new(n_points: u64) -> Self {
        let bucket = (n_points / (TARGET_POINTS / 2)).max(1);
        Self {
            bucket,
            count: 0,
            lo: (0.0, 0.0),
            hi: (0.0, 0.0),
            points: Vec::with_capacity((2 * n_points / bucket + 4) as usize),
        }
    }

    /// Adds the point `(x, y)`.
    pub fn push(&mut self, x: f64, y: f64) {
        if self.count == 0 {
            self.lo = (x, y);
            self.hi = (x, y);
        } else {
            if y < self.lo.1 {
                self.lo = (x, y);
            }
            if y > self.hi.1 {
                self.hi = (x, y);
            }
        }
        self.count += 1;
        if self.count == self.bucket {
            self.flush();
        }
    }

    fn flush(&mut self) {
        if self.count == 0 {
            return;
        }
        let (a, b) = if self.lo.0 <= self.hi.0 {
            (self.lo, self.hi)
        } else {
            (self.hi, self.lo)
        };
        self.points.push(a);
        if b != a {
            self.points.push(b);
        }
        self.count = 0;
    }

    /// The kept points.
    pub fn into_points(mut self) -> Vec<(f64, f64)> {
        self.flush();
        self.points
    }
}

/// The plotted quantities of one run.
#[derive(Debug, Clone)]
pub struct Traces {
    /// Contact force of each wheelset (kN) against that wheelset's position (m).
    pub contact_force_kn_vs_x: [Envelope; 4],
    /// Car body vertical acceleration (m/s^2) against time (s).
    pub carbody_acc_vs_t: Envelope,
    /// Rail displacement (mm, downward +) at each sensor against time (s).
    pub rail_u_sensor_mm_vs_t: Vec<Envelope>,
    /// Rail displacement (mm, downward +) at each failed fastener against time (s).
    pub rail_u_failed_mm_vs_t: Vec<Envelope>,
}

impl Traces {
    /// Empty traces for a run of `n_steps` steps with the watch points of `s`.
    pub fn new(s: &Sample, n_steps: u64) -> Self {
        let n = n_steps + 1;
        Self {
            contact_force_kn_vs_x: std::array::from_fn(|_| Envelope::new(n)),
            carbody_acc_vs_t: Envelope::new(n),
            rail_u_sensor_mm_vs_t: s.sensor_x_m.iter().map(|_| Envelope::new(n)).collect(),
            rail_u_failed_mm_vs_t: s
                .failed_fastener_x_m
                .iter()
                .map(|_| Envelope::new(n))
                .collect(),
        }
    }

    /// Records one time point.
    pub fn push(&mut self, s: &Sample) {
        for (j, e) in self.contact_force_kn_vs_x.iter_mut().enumerate() {
            e.push(s.wheelset_x_m(j), s.contact_force_n[j] * 1e-3);
        }
        self.carbody_acc_vs_t.push(s.time_s, s.carbody_acc_m_s2);
        for (e, &u) in self
            .rail_u_sensor_mm_vs_t
            .iter_mut()
            .zip(&s.rail_u_sensors_m)
        {
            e.push(s.time_s, u * 1e3);
        }
        for (e, &u) in self
            .rail_u_failed_mm_vs_t
            .iter_mut()
            .zip(&s.rail_u_failed_m)
        {
            e.push(s.time_s, u * 1e3);
        }
    }

    /// The finished curves.
    pub fn finish(self) -> FinishedTraces {
        FinishedTraces {
            contact_force_kn_vs_x: self.contact_force_kn_vs_x.map(Envelope::into_points),
            carbody_acc_vs_t: self.carbody_acc_vs_t.into_points(),
            rail_u_sensor_mm_vs_t: self
                .rail_u_sensor_mm_vs_t
                .into_iter()
                .map(Envelope::into_points)
                .collect(),
            rail_u_failed_mm_vs_t: self
                .rail_u_failed_mm_vs_t
                .into_iter()
                .map(Envelope::into_points)
                .collect(),
        }
    }
}

/// The curves of a finished run (same meaning and units as [`Traces`]).
#[derive(Debug, Clone)]
pub struct FinishedTraces {
    pub contact_force_kn_vs_x: [Vec<(f64, f64)>; 4],
    pub carbody_acc_vs_t: Vec<(f64, f64)>,
    pub rail_u_sensor_mm_vs_t: Vec<Vec<(f64, f64)>>,
    pub rail_u_failed_mm_vs_t: Vec<Vec<(f64, f64)>>,
}

/// One labelled curve of a chart.
pub struct Curve<'a> {
    pub label: String,
    pub points: &'a [(f64, f64)],
}

/// A line chart: title, axis descriptions and curves.
pub struct Chart<'a> {
    pub title: String,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub curves: Vec<Curve<'a>>,
}

const COLOURS: [RGBColor; 5] = [
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(0, 140, 60),
    RGBColor(120, 60, 160),
    RGBColor(0, 0, 0),
];

/// Height of one legend row and the legend's padding, and of the plotting area, in pixels
/// (a 600 px image less the caption, the x label area and the margins).
const LEGEND_ROW_PX: f64 = 21.0;
const LEGEND_PAD_PX: f64 = 30.0;
const PLOT_AREA_PX: f64 = 490.0;

/// Whether two curves have the same points (to 1e-9 of their largest magnitude).
fn coincide(a: &[(f64, f64)], b: &[(f64, f64)]) -> bool {
    let scale = a.iter().map(|p| p.1.abs()).fold(0.0, f64::max).max(1e-300);
    !a.is_empty()
        && a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(p, q)| p.0 == q.0 && (p.1 - q.1).abs() <= 1e-9 * scale)
}

/// Draws `chart` to the PNG `path`, through a temporary file renamed on success.
pub fn draw(path: &Path, chart: &Chart) -> Result<PathBuf, CliError> {
    draw_with_zoom(path, chart, None)
}

/// Draws `chart` to the PNG `path` and, with `zoom_x = Some((a, b))`, a second panel below
/// it of the same curves over `a <= x <= b` (m or s, the chart's x), where curves that
/// overlap at full scale come apart.
pub fn draw_with_zoom(
    path: &Path,
    chart: &Chart,
    zoom_x: Option<(f64, f64)>,
) -> Result<PathBuf, CliError> {
    let tmp = atomic_file::temp_beside(path, ".png")?;
    let size = if zoom_x.is_some() { ZOOMED_SIZE } else { SIZE };
    render_on(
        BitMapBackend::new(tmp.path(), size).into_drawing_area(),
        chart,
        zoom_x,
    )
    .map_err(|e| CliError::Other(format!("{}: drawing failed: {e}", path.display())))?;
    atomic_file::persist(tmp, path)
}

/// Image size of every chart, pixels.
const SIZE: (u32, u32) = (1000, 600);
/// Image size of a chart with a zoom panel below it, pixels.
const ZOOMED_SIZE: (u32, u32) = (1000, 1100);

fn render_on<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    chart: &Chart,
    zoom_x: Option<(f64, f64)>,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    match zoom_x {
        None => render_panel(&root, chart, None, &chart.title)?,
        Some((a, b)) => {
            let (upper, lower) = root.split_vertically(SIZE.1);
            render_panel(&upper, chart, None, &chart.title)?;
            let caption = format!("zoom: {a} <= x <= {b}");
            render_panel(&lower, chart, Some((a, b)), &caption)?;
        }
    }
    root.present()?;
    Ok(())
}

/// One panel of `chart` on `root`: every curve, or with `x_range` only its points within.
fn render_panel<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    chart: &Chart,
    x_range: Option<(f64, f64)>,
    caption: &str,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let inside = |x: f64| match x_range {
        Some((a, b)) => x >= a && x <= b,
        None => true,
    };
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for c in &chart.curves {
        for &(x, y) in c.points.iter().filter(|p| inside(p.0)) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite()) {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    let pad = if y1 > y0 {
        0.05 * (y1 - y0)
    } else {
        0.5 * y0.abs().max(1e-12)
    };
    let (y0, mut y1) = (y0 - pad, y1 + pad);
    let legend = chart.curves.len() > 1 || chart.curves.iter().any(|c| !c.label.is_empty());
    if legend {
        // Headroom above the curves for the legend, so that it covers none of them.
        let legend_px = LEGEND_ROW_PX * chart.curves.len() as f64 + LEGEND_PAD_PX;
        y1 += (y1 - y0) * legend_px / (PLOT_AREA_PX - legend_px);
    }
    // A curve that coincides with a later one (a failed fastener that is also a sensor) is
    // drawn wide and pale underneath it, so that both stay visible.
    let under: Vec<bool> = chart
        .curves
        .iter()
        .enumerate()
        .map(|(i, c)| {
            chart.curves[i + 1..]
                .iter()
                .any(|later| coincide(c.points, later.points))
        })
        .collect();

    if let Some((a, b)) = x_range {
        (x0, x1) = (a, b);
    }
    let mut ctx = ChartBuilder::on(root)
        .caption(caption, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    ctx.configure_mesh()
        .x_desc(chart.x_label)
        .y_desc(chart.y_label)
        .label_style(("sans-serif", 15))
        .draw()?;
    for (i, c) in chart.curves.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let style = if under[i] {
            colour.mix(0.45).stroke_width(6)
        } else {
            colour.stroke_width(1)
        };
        let legend_style = if under[i] {
            style
        } else {
            colour.stroke_width(2)
        };
        let points = c.points.iter().copied().filter(|p| inside(p.0));
        ctx.draw_series(LineSeries::new(points, style))?
            .label(c.label.clone())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], legend_style));
    }
    if legend {
        ctx.configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelope_keeps_extremes_of_each_bucket() {
        let n = 100_000u64;
        let mut e = Envelope::new(n);
        for i in 0..n {
            // A spike at i = 51_234 must survive the decimation.
            let y = if i == 51_234 {
                10.0
            } else {
                (i as f64 * 0.01).sin()
            };
            e.push(i as f64, y);
        }
        let p = e.into_points();
        assert!(p.len() as u64 <= TARGET_POINTS + 2, "{} points", p.len());
        assert!(p.contains(&(51_234.0, 10.0)));
        assert!(p.windows(2).all(|w| w[0].0 < w[1].0), "kept in x order");
    }

    /// A chart drawn into memory: RGB bytes, row by row.
    fn pixels(chart: &Chart) -> Vec<u8> {
        let mut buf = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
        render_on(
            BitMapBackend::with_buffer(&mut buf, SIZE).into_drawing_area(),
            chart,
            None,
        )
        .unwrap();
        buf
    }

    fn count(buf: &[u8], c: RGBColor, columns: std::ops::Range<u32>) -> usize {
        buf.chunks(3)
            .enumerate()
            .filter(|(i, p)| {
                columns.contains(&(*i as u32 % SIZE.0)) && p[0] == c.0 && p[1] == c.1 && p[2] == c.2
            })
            .count()
    }

    #[test]
    fn the_legend_covers_no_curve() {
        // Two flat curves at the extremes of the range, over the whole width: without headroom
        // the upper one would run under the legend box in the upper right corner.
        let top: Vec<(f64, f64)> = (0..=100).map(|i| (f64::from(i), 1.0)).collect();
        let bottom: Vec<(f64, f64)> = (0..=100).map(|i| (f64::from(i), 0.0)).collect();
        let long = "a label long enough to make the legend box wide".to_string();
        let chart = Chart {
            title: "t".into(),
            x_label: "x",
            y_label: "y",
            curves: vec![
                Curve {
                    label: long.clone(),
                    points: &top,
                },
                Curve {
                    label: long,
                    points: &bottom,
                },
            ],
        };
        let buf = pixels(&chart);
        // The columns of the legend's labels (right of its sample lines): both curves are
        // still drawn there in their own colours, uncovered.
        for (i, c) in COLOURS[..2].iter().enumerate() {
            assert!(
                count(&buf, *c, 900..980) >= 60,
                "curve {i} is covered by the legend"
            );
        }
    }

    #[test]
    fn a_curve_under_an_identical_one_stays_visible() {
        let a: Vec<(f64, f64)> = (0..=200)
            .map(|i| (f64::from(i), (f64::from(i) * 0.1).sin()))
            .collect();
        let b = a.clone();
        assert!(coincide(&a, &b) && !coincide(&a, &a[1..]));
        let chart = Chart {
            title: "t".into(),
            x_label: "x",
            y_label: "y",
            curves: vec![
                Curve {
                    label: "failed fastener".into(),
                    points: &a,
                },
                Curve {
                    label: "sensor".into(),
                    points: &b,
                },
            ],
        };
        let buf = pixels(&chart);
        let pale = COLOURS[0].mix(0.45);
        // The pale wide band of the first curve is blended with white: find its colour.
        let band = RGBColor(
            (f64::from(COLOURS[0].0) * pale.3 + 255.0 * (1.0 - pale.3)).round() as u8,
            (f64::from(COLOURS[0].1) * pale.3 + 255.0 * (1.0 - pale.3)).round() as u8,
            (f64::from(COLOURS[0].2) * pale.3 + 255.0 * (1.0 - pale.3)).round() as u8,
        );
        let near = |p: &[u8]| {
            (i32::from(p[0]) - i32::from(band.0)).abs() <= 3
                && (i32::from(p[1]) - i32::from(band.1)).abs() <= 3
                && (i32::from(p[2]) - i32::from(band.2)).abs() <= 3
        };
        let band_px = buf.chunks(3).filter(|p| near(p)).count();
        let top_px = count(&buf, COLOURS[1], 0..SIZE.0);
        assert!(band_px > 2000, "the first curve's band: {band_px} pixels");
        assert!(top_px > 200, "the second curve on top: {top_px} pixels");
    }

    #[test]
    fn a_zoom_panel_shows_curves_apart_that_overlap_at_full_scale() {
        // 160 cycles of the same ripple, and a second curve that differs only near x = 66.
        let a: Vec<(f64, f64)> = (0..=16_000)
            .map(|i| {
                let x = f64::from(i) * 0.00625;
                (x, (x * 10.0).sin())
            })
            .collect();
        let b: Vec<(f64, f64)> = a
            .iter()
            .map(|&(x, y)| (x, y + 0.4 * (-(x - 66.0) * (x - 66.0)).exp()))
            .collect();
        let chart = Chart {
            title: "t".into(),
            x_label: "x",
            y_label: "y",
            curves: vec![
                Curve {
                    label: "a".into(),
                    points: &a,
                },
                Curve {
                    label: "b".into(),
                    points: &b,
                },
            ],
        };
        let mut buf = vec![0u8; (ZOOMED_SIZE.0 * ZOOMED_SIZE.1 * 3) as usize];
        render_on(
            BitMapBackend::with_buffer(&mut buf, ZOOMED_SIZE).into_drawing_area(),
            &chart,
            Some((62.0, 70.0)),
        )
        .unwrap();
        let lower = &buf[(SIZE.0 * SIZE.1 * 3) as usize..];
        let px = |c: RGBColor| {
            lower
                .chunks(3)
                .filter(|p| p[0] == c.0 && p[1] == c.1 && p[2] == c.2)
                .count()
        };
        // Both curves drawn in the zoom panel: the first is not hidden under the second.
        assert!(px(COLOURS[0]) > 1000, "curve a: {} pixels", px(COLOURS[0]));
        assert!(px(COLOURS[1]) > 1000, "curve b: {} pixels", px(COLOURS[1]));
    }

    #[test]
    fn short_curves_are_kept_whole() {
        let mut e = Envelope::new(10);
        for i in 0..10 {
            e.push(i as f64, (i * i) as f64);
        }
        assert_eq!(e.into_points().len(), 10);
    }
}

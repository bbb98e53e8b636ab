//! SVG pictures: the motion of a run (robots and ladder every few steps, in
//! the style of the paper's Fig. 3, 4, 6, 7 and 8) and simple line charts
//! (the finish-time curves of Fig. 5).
//!
//! World coordinates are y-up, as in the paper; the drawing flips them.

use crate::model::{Pair, PairState, Point};
use crate::sim::Trace;
use crate::world::Bounds;
use svg::Document;
use svg::node::element::path::Data;
use svg::node::element::{Circle, Group, Line, Path, Polygon, Rectangle, Text};

/// Colours of robots A and B.
const ROBOT_COLOURS: [&str; 2] = ["#1f77b4", "#d62728"];
/// Colours of chart series, cycled.
const SERIES_COLOURS: [&str; 8] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
];

/// Everything drawn in a motion picture.
#[derive(Debug, Clone)]
pub struct MotionFigure<'a> {
    /// Caption at the top.
    pub title: String,
    /// The robots and the ladder.
    pub pair: &'a Pair,
    /// The recorded run.
    pub trace: &'a Trace,
    /// The goal configuration, drawn dashed.
    pub goal: PairState,
    /// Workspace bounds, if any.
    pub bounds: Option<Bounds>,
    /// Obstacle outlines (closed polygons), filled grey.
    pub obstacles: Vec<Vec<Point>>,
    /// Intended paths, drawn as small circles (paper Fig. 7), one per robot or none.
    pub paths: Vec<Vec<Point>>,
    /// Draw the robots and the ladder every this many steps (default: about 12 poses per run).
    pub every: usize,
}

impl<'a> MotionFigure<'a> {
    /// A figure of a run in free space, drawing about 12 poses.
    pub fn new(
        title: impl Into<String>,
        pair: &'a Pair,
        trace: &'a Trace,
        goal: PairState,
    ) -> Self {
        let every = (trace.steps.len() / 12).max(1);
        MotionFigure {
            title: title.into(),
            pair,
            trace,
            goal,
            bounds: None,
            obstacles: Vec::new(),
            paths: Vec::new(),
            every,
        }
    }
}

/// Maps world coordinates into the SVG's y-down frame.
struct Frame {
    min: Point,
    max: Point,
    scale: f64,
    margin: f64,
    top: f64,
}

impl Frame {
    fn fit(points: impl Iterator<Item = Point>, width: f64, pad: f64, top: f64) -> Frame {
        let mut min = Point::new(f64::INFINITY, f64::INFINITY);
        let mut max = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in points {
            min = min.inf(&p);
            max = max.sup(&p);
        }
        if !min.x.is_finite() {
            min = Point::new(0.0, 0.0);
            max = Point::new(1.0, 1.0);
        }
        min -= nalgebra::Vector2::repeat(pad);
        max += nalgebra::Vector2::repeat(pad);
        let margin = 10.0;
        let scale = (width - 2.0 * margin) / (max.x - min.x).max(1e-9);
        Frame {
            min,
            max,
            scale,
            margin,
            top,
        }
    }
    fn x(&self, p: Point) -> f64 {
        self.margin + (p.x - self.min.x) * self.scale
    }
    fn y(&self, p: Point) -> f64 {
        self.top + self.margin + (self.max.y - p.y) * self.scale
    }
    fn len(&self, d: f64) -> f64 {
        d * self.scale
    }
    fn width(&self) -> f64 {
        2.0 * self.margin + (self.max.x - self.min.x) * self.scale
    }
    fn height(&self) -> f64 {
        self.top + 2.0 * self.margin + (self.max.y - self.min.y) * self.scale
    }
}

fn pose(frame: &Frame, pair: &Pair, s: &PairState, opacity: f64, dashed: bool) -> Group {
    let mut g = Group::new().set("opacity", opacity);
    let [e0, e1] = s.ladder_ends(pair.ladder_length);
    let mut ladder = Line::new()
        .set("x1", frame.x(e0))
        .set("y1", frame.y(e0))
        .set("x2", frame.x(e1))
        .set("y2", frame.y(e1))
        .set("stroke", "#444")
        .set("stroke-width", 2);
    if dashed {
        ladder = ladder.set("stroke-dasharray", "4 3");
    }
    g = g.add(ladder);
    for ((p, robot), colour) in s.pos.iter().zip(&pair.robots).zip(ROBOT_COLOURS) {
        let mut c = Circle::new()
            .set("cx", frame.x(*p))
            .set("cy", frame.y(*p))
            .set("r", frame.len(robot.radius))
            .set("fill", if dashed { "none" } else { colour })
            .set("fill-opacity", 0.35)
            .set("stroke", colour);
        if dashed {
            c = c.set("stroke-dasharray", "3 2");
        }
        g = g.add(c);
    }
    g
}

/// Draws a run as an SVG document (robots and ladder every few steps,
/// the paths of the robot centres, obstacles, intended paths, the goal).
///
/// ```
/// use ladder::paper::sec3::alg1_pair;
/// use ladder::output::render::{motion_svg, MotionFigure};
/// use ladder::scenario::Fig2;
/// use ladder::sim::{simulate, SimConfig};
/// let f = Fig2::paper(30.0, 200.0, 1.0);
/// let inst = f.instance().unwrap();
/// let (mut a, mut b) = alg1_pair(&f, &Default::default());
/// let (_, trace) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
/// let svg = motion_svg(&MotionFigure::new("Fig. 3", &inst.pair, &trace, inst.goal));
/// assert!(svg.starts_with("<svg") && svg.contains("Fig. 3"));
/// ```
pub fn motion_svg(fig: &MotionFigure<'_>) -> String {
    let mut pts: Vec<Point> = Vec::new();
    for s in &fig.trace.steps {
        let st = PairState { pos: s.pos };
        pts.extend(s.pos);
        pts.extend(st.ladder_ends(fig.pair.ladder_length));
    }
    pts.extend(fig.goal.pos);
    pts.extend(fig.goal.ladder_ends(fig.pair.ladder_length));
    if let Some(b) = fig.bounds {
        pts.extend([b.min, b.max]);
    }
    for o in fig.obstacles.iter().chain(&fig.paths) {
        pts.extend(o.iter().copied());
    }
    let pad = fig.pair.robots[0].radius.max(fig.pair.robots[1].radius) + 5.0;
    let frame = Frame::fit(pts.into_iter(), 800.0, pad, 24.0);
    let mut doc = Document::new()
        .set("xmlns", "http://www.w3.org/2000/svg")
        .set("width", frame.width())
        .set("height", frame.height())
        .set("viewBox", (0.0, 0.0, frame.width(), frame.height()))
        .add(
            Rectangle::new()
                .set("width", "100%")
                .set("height", "100%")
                .set("fill", "white"),
        )
        .add(
            Text::new(fig.title.clone())
                .set("x", frame.margin)
                .set("y", 17)
                .set("font-family", "sans-serif")
                .set("font-size", 14),
        );
    if let Some(b) = fig.bounds {
        doc = doc.add(
            Rectangle::new()
                .set("x", frame.x(Point::new(b.min.x, b.max.y)))
                .set("y", frame.y(Point::new(b.min.x, b.max.y)))
                .set("width", frame.len(b.max.x - b.min.x))
                .set("height", frame.len(b.max.y - b.min.y))
                .set("fill", "none")
                .set("stroke", "black"),
        );
    }
    for o in &fig.obstacles {
        let points: Vec<String> = o
            .iter()
            .map(|p| format!("{:.2},{:.2}", frame.x(*p), frame.y(*p)))
            .collect();
        doc = doc.add(
            Polygon::new()
                .set("points", points.join(" "))
                .set("fill", "#bbb")
                .set("stroke", "#555"),
        );
    }
    for (i, path) in fig.paths.iter().enumerate() {
        let mut g = Group::new()
            .set("fill", "none")
            .set("stroke", ROBOT_COLOURS[i % 2])
            .set("stroke-width", 0.8);
        for p in path {
            g = g.add(
                Circle::new()
                    .set("cx", frame.x(*p))
                    .set("cy", frame.y(*p))
                    .set("r", 2.0),
            );
        }
        doc = doc.add(g);
    }
    // Paths of the robot centres.
    for (i, colour) in ROBOT_COLOURS.iter().enumerate() {
        if let Some(first) = fig.trace.steps.first() {
            let mut d = Data::new().move_to((frame.x(first.pos[i]), frame.y(first.pos[i])));
            for s in &fig.trace.steps[1..] {
                d = d.line_to((frame.x(s.pos[i]), frame.y(s.pos[i])));
            }
            doc = doc.add(
                Path::new()
                    .set("d", d)
                    .set("fill", "none")
                    .set("stroke", *colour)
                    .set("stroke-width", 1),
            );
        }
    }
    doc = doc.add(pose(&frame, fig.pair, &fig.goal, 1.0, true));
    let n = fig.trace.steps.len();
    let every = fig.every.max(1);
    for (j, s) in fig.trace.steps.iter().enumerate() {
        if j % every == 0 || j + 1 == n {
            let st = PairState { pos: s.pos };
            let opacity = 0.35 + 0.65 * (j as f64 / n.max(1) as f64);
            doc = doc.add(pose(&frame, fig.pair, &st, opacity, false));
        }
    }
    doc.to_string()
}

/// One series of a line chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// The points, drawn in order.
    pub points: Vec<(f64, f64)>,
}

/// A line chart with axes, ticks and a legend.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Caption.
    pub title: String,
    /// Label of the x axis.
    pub x_label: String,
    /// Label of the y axis.
    pub y_label: String,
    /// The series.
    pub series: Vec<Series>,
}

/// A tick's label without the floating-point noise of its computation
/// (`1.2000000000000002` is drawn as `1.2`).
fn tick_label(t: f64) -> String {
    let r = (t * 1e9).round() / 1e9;
    format!("{}", if r == 0.0 { 0.0 } else { r })
}

fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    let span = (hi - lo).max(1e-9);
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let mut t = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while t <= hi + 1e-9 * span {
        out.push(t);
        t += step;
    }
    out
}

/// Draws a line chart as an SVG document.
///
/// ```
/// use ladder::output::render::{line_chart_svg, LineChart, Series};
/// let c = LineChart { title: "Fig. 5".into(), x_label: "alpha".into(), y_label: "time".into(),
///     series: vec![Series { name: "k = 1".into(), points: vec![(0.0, 226.0), (90.0, 201.0)] }] };
/// let svg = line_chart_svg(&c);
/// assert!(svg.contains("k = 1") && svg.contains("<path"));
/// ```
pub fn line_chart_svg(chart: &LineChart) -> String {
    let (w, h) = (640.0, 420.0);
    let (left, right, top, bottom) = (60.0, 110.0, 30.0, 45.0);
    let all: Vec<(f64, f64)> = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = all.iter().fold(
        (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ),
        |(a, b, c, d), (x, y)| (a.min(*x), b.max(*x), c.min(*y), d.max(*y)),
    );
    if !x0.is_finite() {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if x1 - x0 < 1e-9 {
        x1 = x0 + 1.0;
    }
    let pad = ((y1 - y0) * 0.05).max(0.5);
    y0 -= pad;
    y1 += pad;
    let px = |x: f64| left + (x - x0) / (x1 - x0) * (w - left - right);
    let py = |y: f64| top + (y1 - y) / (y1 - y0) * (h - top - bottom);
    let text = |s: &str, x: f64, y: f64, anchor: &str| {
        Text::new(s.to_string())
            .set("x", x)
            .set("y", y)
            .set("font-family", "sans-serif")
            .set("font-size", 12)
            .set("text-anchor", anchor.to_string())
    };
    let mut doc = Document::new()
        .set("xmlns", "http://www.w3.org/2000/svg")
        .set("width", w)
        .set("height", h)
        .set("viewBox", (0.0, 0.0, w, h))
        .add(
            Rectangle::new()
                .set("width", "100%")
                .set("height", "100%")
                .set("fill", "white"),
        )
        .add(text(&chart.title, w / 2.0, 18.0, "middle"))
        .add(text(
            &chart.x_label,
            (left + w - right) / 2.0,
            h - 8.0,
            "middle",
        ))
        .add(
            text(&chart.y_label, 14.0, (top + h - bottom) / 2.0, "middle").set(
                "transform",
                format!("rotate(-90 14 {})", (top + h - bottom) / 2.0),
            ),
        )
        .add(
            Rectangle::new()
                .set("x", left)
                .set("y", top)
                .set("width", w - left - right)
                .set("height", h - top - bottom)
                .set("fill", "none")
                .set("stroke", "black"),
        );
    for t in nice_ticks(x0, x1, 8) {
        doc = doc
            .add(
                Line::new()
                    .set("x1", px(t))
                    .set("x2", px(t))
                    .set("y1", h - bottom)
                    .set("y2", h - bottom + 4.0)
                    .set("stroke", "black"),
            )
            .add(text(&tick_label(t), px(t), h - bottom + 16.0, "middle"));
    }
    for t in nice_ticks(y0, y1, 6) {
        doc = doc
            .add(
                Line::new()
                    .set("x1", left - 4.0)
                    .set("x2", left)
                    .set("y1", py(t))
                    .set("y2", py(t))
                    .set("stroke", "black"),
            )
            .add(
                Line::new()
                    .set("x1", left)
                    .set("x2", w - right)
                    .set("y1", py(t))
                    .set("y2", py(t))
                    .set("stroke", "#eee"),
            )
            .add(text(&tick_label(t), left - 6.0, py(t) + 4.0, "end"));
    }
    for (i, s) in chart.series.iter().enumerate() {
        let colour = SERIES_COLOURS[i % SERIES_COLOURS.len()];
        let mut d = Data::new();
        let mut first = true;
        for &(x, y) in &s.points {
            if !(x.is_finite() && y.is_finite()) {
                first = true;
                continue;
            }
            d = if first {
                d.move_to((px(x), py(y)))
            } else {
                d.line_to((px(x), py(y)))
            };
            first = false;
        }
        doc = doc
            .add(
                Path::new()
                    .set("d", d)
                    .set("fill", "none")
                    .set("stroke", colour)
                    .set("stroke-width", 1.5),
            )
            .add(
                Line::new()
                    .set("x1", w - right + 10.0)
                    .set("x2", w - right + 30.0)
                    .set("y1", top + 10.0 + 16.0 * i as f64)
                    .set("y2", top + 10.0 + 16.0 * i as f64)
                    .set("stroke", colour)
                    .set("stroke-width", 2),
            )
            .add(text(
                &s.name,
                w - right + 34.0,
                top + 14.0 + 16.0 * i as f64,
                "start",
            ));
    }
    doc.to_string()
}

#[cfg(test)]
mod tick_tests {
    use super::*;

    /// Regression: tick labels were printed raw, e.g. `1.5999999999999999`.
    #[test]
    fn tick_labels_carry_no_floating_point_noise() {
        let c = LineChart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![Series {
                name: "s".into(),
                points: vec![(8.0, 0.79), (32.0, 1.63)],
            }],
        };
        let svg = line_chart_svg(&c);
        for label in svg.split("</text>").filter_map(|t| t.rsplit('>').next()) {
            assert!(
                !label.contains("0000") && !label.contains("9999"),
                "{label}"
            );
        }
        assert_eq!(tick_label(0.1 + 0.2), "0.3");
        assert_eq!(tick_label(-0.0), "0");
    }
}

//! A self-contained HTML page that animates a run: the workspace, the
//! obstacles, the goal, and the pair moving step by step (no network: the
//! data and the script are inline).
//!
//! The page plays once on load (about two seconds), then shows the final
//! frame; `#final` in the URL jumps there at once. The element `#status`
//! carries `data-frame` (the step shown) and `data-final="true"` once the
//! final frame is drawn, which the headless browser test reads.

use crate::sim::{Instance, Trace};
use serde::Serialize;

#[derive(Serialize)]
struct PageData<'a> {
    title: &'a str,
    ladder: f64,
    radii: [f64; 2],
    bounds: Option<[f64; 4]>,
    obstacles: Vec<Vec<[f64; 2]>>,
    goal: [[f64; 2]; 2],
    /// Per step: t, ax, ay, bx, by, offset.
    steps: Vec<[f64; 6]>,
}

const SCRIPT: &str = r#"
const D = JSON.parse(document.getElementById('data').textContent);
const NS = 'http://www.w3.org/2000/svg';
const svg = document.getElementById('view');
const pts = [];
D.steps.forEach(s => { pts.push([s[1], s[2]], [s[3], s[4]]); });
D.goal.forEach(p => pts.push(p));
D.obstacles.forEach(o => o.forEach(p => pts.push(p)));
if (D.bounds) { pts.push([D.bounds[0], D.bounds[1]], [D.bounds[2], D.bounds[3]]); }
const pad = Math.max(D.radii[0], D.radii[1]) + D.ladder / 2 + 5;
let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
pts.forEach(p => { x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]); });
x0 -= pad; y0 -= pad; x1 += pad; y1 += pad;
svg.setAttribute('viewBox', `${x0} ${-y1} ${x1 - x0} ${y1 - y0}`);
function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  (parent || svg).appendChild(e);
  return e;
}
if (D.bounds) {
  el('rect', {x: D.bounds[0], y: -D.bounds[3], width: D.bounds[2] - D.bounds[0], height: D.bounds[3] - D.bounds[1], fill: 'none', stroke: 'black', 'vector-effect': 'non-scaling-stroke'});
}
D.obstacles.forEach(o => el('polygon', {points: o.map(p => `${p[0]},${-p[1]}`).join(' '), fill: '#bbb', stroke: '#555', 'vector-effect': 'non-scaling-stroke'}));
const colours = ['#1f77b4', '#d62728'];
D.goal.forEach((p, i) => el('circle', {cx: p[0], cy: -p[1], r: D.radii[i], fill: 'none', stroke: colours[i], 'stroke-dasharray': '3 2', 'vector-effect': 'non-scaling-stroke'}));
const trails = colours.map(c => el('polyline', {points: '', fill: 'none', stroke: c, 'vector-effect': 'non-scaling-stroke'}));
const ladder = el('line', {id: 'ladder', stroke: '#444', 'stroke-width': 2, 'vector-effect': 'non-scaling-stroke'});
const robots = colours.map((c, i) => el('circle', {id: 'robot-' + 'ab'[i], r: D.radii[i], fill: c, 'fill-opacity': 0.4, stroke: c, 'vector-effect': 'non-scaling-stroke'}));
const status = document.getElementById('status');
const slider = document.getElementById('slider');
slider.max = D.steps.length - 1;
function show(k) {
  const s = D.steps[k];
  const a = [s[1], s[2]], b = [s[3], s[4]];
  const dx = b[0] - a[0], dy = b[1] - a[1], d = Math.hypot(dx, dy) || 1;
  const mx = (a[0] + b[0]) / 2, my = (a[1] + b[1]) / 2, h = D.ladder / 2;
  ladder.setAttribute('x1', mx - dx / d * h); ladder.setAttribute('y1', -(my - dy / d * h));
  ladder.setAttribute('x2', mx + dx / d * h); ladder.setAttribute('y2', -(my + dy / d * h));
  [a, b].forEach((p, i) => { robots[i].setAttribute('cx', p[0]); robots[i].setAttribute('cy', -p[1]); });
  trails.forEach((t, i) => t.setAttribute('points', D.steps.slice(0, k + 1).map(q => `${q[1 + 2 * i]},${-q[2 + 2 * i]}`).join(' ')));
  const last = k === D.steps.length - 1;
  status.textContent = `t = ${s[0]} of ${D.steps[D.steps.length - 1][0]}, offset ${s[5].toFixed(3)}` + (last ? ' (final frame)' : '');
  status.dataset.frame = String(s[0]);
  status.dataset.final = last ? 'true' : 'false';
  slider.value = k;
}
let frame = 0, timer = null;
const stride = Math.max(1, Math.ceil(D.steps.length / 100));
function tick() {
  frame = Math.min(frame + stride, D.steps.length - 1);
  show(frame);
  if (frame === D.steps.length - 1) { clearInterval(timer); timer = null; }
}
function play() { if (frame === D.steps.length - 1) frame = 0; if (!timer) timer = setInterval(tick, 20); }
document.getElementById('play').onclick = () => { if (timer) { clearInterval(timer); timer = null; } else play(); };
slider.oninput = () => { if (timer) { clearInterval(timer); timer = null; } frame = Number(slider.value); show(frame); };
if (location.hash === '#final') { frame = D.steps.length - 1; show(frame); } else { show(0); play(); }
"#;

/// The page for `trace` of `instance`.
///
/// ```
/// use ladder::sim::{simulate, SimConfig};
/// use ladder::policy::Alg1;
/// let inst = ladder::scenario::Fig2::paper(30.0, 200.0, 1.0).instance().unwrap();
/// let (_, trace) = simulate(&inst, &SimConfig::default(),
///     [&mut Alg1::new(Default::default(), 1.0), &mut Alg1::new(Default::default(), 1.0)]).unwrap();
/// let html = ladder::output::animate::motion_html("Fig. 3", &inst, &trace);
/// assert!(html.starts_with("<!DOCTYPE html>"));
/// assert!(!html.contains("<script src") && !html.contains("https://"));
/// ```
pub fn motion_html(title: &str, instance: &Instance, trace: &Trace) -> String {
    let data = PageData {
        title,
        ladder: instance.pair.ladder_length,
        radii: [
            instance.pair.robots[0].radius,
            instance.pair.robots[1].radius,
        ],
        bounds: instance
            .world
            .bounds
            .map(|b| [b.min.x, b.min.y, b.max.x, b.max.y]),
        obstacles: instance
            .world
            .obstacle_outlines()
            .into_iter()
            .map(|o| o.into_iter().map(|p| [p.x, p.y]).collect())
            .collect(),
        goal: instance.goal.pos.map(|p| [p.x, p.y]),
        steps: trace
            .steps
            .iter()
            .map(|s| {
                [
                    s.t as f64, s.pos[0].x, s.pos[0].y, s.pos[1].x, s.pos[1].y, s.offset,
                ]
            })
            .collect(),
    };
    // `</` cannot end the script element early inside JSON.
    let json = serde_json::to_string(&data)
        .expect("page data serializes")
        .replace("</", "<\\/");
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{t}</title>\n\
<style>body{{font-family:sans-serif;margin:1em}}svg{{width:100%;max-width:900px;height:70vh;border:1px solid #ddd}}</style>\n\
</head>\n<body>\n<h1 style=\"font-size:1.1em\">{t}</h1>\n\
<svg id=\"view\" xmlns=\"http://www.w3.org/2000/svg\" preserveAspectRatio=\"xMidYMid meet\"></svg>\n\
<div><button id=\"play\">play / pause</button> <input id=\"slider\" type=\"range\" min=\"0\" value=\"0\" style=\"width:60%\"> \
<span id=\"status\" data-frame=\"0\" data-final=\"false\">loading</span></div>\n\
<script id=\"data\" type=\"application/json\">{json}</script>\n<script>{SCRIPT}</script>\n</body>\n</html>\n",
        t = escape(title),
    )
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

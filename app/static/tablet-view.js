"use strict";
// The top view drawn only from the crane's data (GET v1/cranes/{id}): outrigger pads (and the mats
// of the form), tyre contact patches on their axles, the slewing centre, the boom foot and the
// counterweight, front at the top, metres as SVG units, with a scale bar. The data has no body
// outline of the carrier, so none is drawn. The capacity around the crane as a polar band over it.
let crane; // { id, p: { name: value } } from the API; undefined while loading, null if not available
let around = null, aroundCtrl = null, bandR = [1, 5.6]; // bandR: the capacity band's radii in the drawing, set by draw()
const dir = (deg, r) => [r * Math.sin(deg * Math.PI / 180), r * Math.cos(deg * Math.PI / 180)]; // slew 0 = over the rear (+y), + = anticlockwise from above
const n3 = (v) => v.toFixed(3);
const RING_M = 0.45; // the marker ring around each support: a drawing size (a pad of 0.4 m would be a dot), not the pad

function supports(sup) { // [x, y] of S0-S3 in metres: x to the right, y towards the rear
  const p = crane.p, k = sup === "tyres" ? "tyre" : "outrigger";
  const fd = p[k + "_front_distance_m"], rd = p[k + "_rear_distance_m"], ft = p[k + "_front_track_m"], rt = p[k + "_rear_track_m"];
  return [[-ft / 2, -fd], [-rt / 2, rd], [rt / 2, rd], [ft / 2, -fd]];
}

function chassis(sup, matSide) { // what the data gives: axles with their contact patches, the support base, pads with their mats
  const p = crane.p, T4 = supports("tyres"), P = supports(sup);
  let s = "<polygon id='support-base' points='" + P.map((q) => q.map(n3).join(",")).join(" ") + "' fill='none' stroke='#777' stroke-width='0.05'/>"; // the tipping lines
  [[0, 3], [1, 2]].forEach(([a, b]) => { s += "<line class='axle' x1='" + n3(T4[a][0]) + "' y1='" + n3(T4[a][1]) + "' x2='" + n3(T4[b][0]) + "' y2='" + n3(T4[b][1]) + "' stroke='#333' stroke-width='0.1'/>"; });
  T4.forEach(([x, y], i) => { // a square of the tyre's contact area (its shape is not in the data, its area is)
    const side = Math.sqrt(p[i === 0 || i === 3 ? "tyre_front_contact_area_m2" : "tyre_rear_contact_area_m2"] || 0);
    if (side > 0) s += "<rect class='tyre' x='" + n3(x - side / 2) + "' y='" + n3(y - side / 2) + "' width='" + n3(side) + "' height='" + n3(side) + "' fill='#333'/>";
  });
  if (sup !== "tyres") P.forEach(([x, y]) => {
    s += "<line class='beam' x1='0' y1='" + n3(y) + "' x2='" + n3(x) + "' y2='" + n3(y) + "' stroke='#333' stroke-width='0.12'/>";
    if (matSide) s += "<rect class='mat' x='" + n3(x - matSide / 2) + "' y='" + n3(y - matSide / 2) + "' width='" + n3(matSide) + "' height='" + n3(matSide) + "' fill='#c9a66b' stroke='#6b4500' stroke-width='0.04'/>";
    s += "<circle class='pad' cx='" + n3(x) + "' cy='" + n3(y) + "' r='" + n3(p.outrigger_pad_diameter_m / 2) + "' fill='#111'/>";
  });
  return s;
}

function boomLabel(bx, by, r) { // two short lines beside the boom's end (placeBoomLabel moves them off the marks)
  const side = Math.abs(bx) > Math.abs(by), anchor = side ? (bx > 0 ? "end" : "start") : bx < -0.5 ? "end" : "start";
  const x = side ? bx : bx + (anchor === "end" ? -0.45 : 0.45), y = side ? by - 1.3 : by - 0.3;
  const lines = r ? [T("boomWord"), T("boomTo", { r: fmt(r) })] : [T("boomWord")];
  return "<text id='boom-label' x='" + n3(x) + "' y='" + n3(y) + "' font-size='0.5' text-anchor='" + anchor + "' fill='#111' font-weight='700'>" +
    lines.map((l, k) => "<tspan x='" + n3(x) + "'" + (k ? " dy='0.6'" : "") + ">" + esc(l) + "</tspan>").join("") + "</text>";
}

// Where the boom's label first covers nothing else drawn (a support ring or its label, the
// counterweight, the hook, the centre, the scale bar, FRONT and REAR) and stays inside the
// drawing, measured as rendered: beside the boom's end, on its other side, then around the hook
// at growing distances; else where it covers least. At a short radius the hook lies between
// the rear pads, where the first place covered S2's ring and label.
function placeBoomLabel(bx, by) {
  const svg = $("top-view"), label = $("boom-label");
  if (!svg || !label || typeof label.getBBox !== "function") return;
  const marks = [...svg.querySelectorAll("circle.sup, .sup-label, #counterweight, #cw-label, #hook, #centre, #scale-bar, .edge-word")].map((e) => e.getBBox());
  const vb = svg.viewBox.baseVal, first = [+label.getAttribute("x"), +label.getAttribute("y"), label.getAttribute("text-anchor")];
  const lines = label.querySelectorAll("tspan").length, up = 0.6 * lines - 0.2; // the first baseline's height under the label's top
  const around = (deg, d) => { // the label's near edge d from the hook in the direction deg (0 = right, 90 = down)
    const cx = Math.cos(deg * Math.PI / 180), cy = Math.sin(deg * Math.PI / 180);
    return [bx + cx * d, by + cy * d + (cy > 0.5 ? up : cy < -0.5 ? -0.6 * (lines - 1) - 0.1 : up / 2 - 0.3 * (lines - 1)),
      cx > 0.3 ? "start" : cx < -0.3 ? "end" : "middle"];
  };
  const tries = [first, [2 * bx - first[0], first[1], first[2] === "end" ? "start" : first[2] === "start" ? "end" : "middle"]];
  for (const d of [0.5, 1.1, 1.8]) for (const deg of [0, 180, 90, 270, 45, 135, 225, 315]) tries.push(around(deg, d));
  const cover = (b) => marks.reduce((sum, m) => sum + Math.max(0, Math.min(b.x + b.width, m.x + m.width) - Math.max(b.x, m.x)) *
    Math.max(0, Math.min(b.y + b.height, m.y + m.height) - Math.max(b.y, m.y)), 0);
  const outside = (b) => Math.max(0, vb.x - b.x) + Math.max(0, b.x + b.width - vb.x - vb.width) + Math.max(0, vb.y - b.y) + Math.max(0, b.y + b.height - vb.y - vb.height);
  const put = ([x, y, anchor]) => {
    label.setAttribute("x", n3(x)); label.setAttribute("y", n3(y)); label.setAttribute("text-anchor", anchor);
    label.querySelectorAll("tspan").forEach((t) => t.setAttribute("x", n3(x)));
  };
  let best = null;
  for (const at of tries) {
    put(at);
    const b = label.getBBox();
    if (b.width === 0) { put(first); return; } // not rendered (a hidden view): the first place stays
    const cost = cover(b) + 10 * outside(b);
    if (cost === 0) return;
    if (!best || cost < best[0]) best = [cost, at];
  }
  put(best[1]);
}

function scaleBar(H) { // 1, 2 or 5 m, about a fifth of the drawing's width
  const m = [1, 2, 5].reduce((b, v) => (Math.abs(v - 0.4 * H) < Math.abs(b - 0.4 * H) ? v : b)), x0 = -H + 0.3, y = H - 0.35;
  return "<g id='scale-bar' data-m='" + m + "'><line x1='" + n3(x0) + "' y1='" + n3(y) + "' x2='" + n3(x0 + m) + "' y2='" + n3(y) + "' stroke='#111' stroke-width='0.1'/>" +
    [x0, x0 + m].map((x) => "<line x1='" + n3(x) + "' y1='" + n3(y - 0.2) + "' x2='" + n3(x) + "' y2='" + n3(y + 0.2) + "' stroke='#111' stroke-width='0.08'/>").join("") +
    "<text x='" + n3(x0 + m / 2) + "' y='" + n3(y - 0.3) + "' text-anchor='middle' font-size='0.5' fill='#111'>" + esc(T("scaleBar", { m: fmt(m) })) + "</text></g>";
}

function draw() { // front at the top, the slewing centre at 0,0; the drawing fits the crane's data, not the other way round
  if (!crane) { $("view").innerHTML = crane === null ? "<p class='muted'>" + esc(T("noGeometry")) + "</p>" : ""; return; }
  const errs = [], sup = $("support").value, type = $("op").value, p = crane.p;
  const th0 = parse("slew0", errs) || 0, amt = type === "slewing" ? (parse("amount", errs) || 0) * Number($("dir").value) : 0;
  const cur = answer && !$("out").classList.contains("stale") ? answer.a : null, gov = cur && HIGHLIGHT.includes(cur.limit) ? supIndex(cur) : -1;
  const P = supports(sup), radius = parse("radius", errs), side = sup !== "tyres" && $("mats").value === "square" ? parse("matside", errs) : null;
  const back = p.boom_foot_behind_axis_m + p.counterweight_behind_foot_m;
  const ext = Math.max(back, ...supports("tyres").concat(supports("outriggers")).flat().map(Math.abs)), H = Math.max(ext + 2.6, 6);
  bandR = [1.0, H - 1.2]; // the capacity band's inner and outer radius in the drawing (a load scale, not metres)
  const title = T("viewTitle", { d: fmt(th0, 0) }) + (amt ? T("viewSlewing", { d: fmt(Math.abs(amt), 0), dir: T(amt > 0 ? "dir_slewing_p" : "dir_slewing_n") }) : "") +
    (gov >= 0 ? T("viewGov", { pad: pad(gov, sup) }) : "");
  let s = "<svg id='top-view' viewBox='" + [-H, -H - 0.2, 2 * H, 2 * H + 0.4].map(n3).join(" ") + "' role='img' aria-labelledby='view-t'><title id='view-t'>" + esc(title) + "</title>" +
    chassis(sup, side > 0 ? side : null) + "<text class='edge-word' x='0' y='" + n3(-H + 0.5) + "' text-anchor='middle' font-size='0.6' font-weight='700' fill='#111'>" + esc(T("front")) + "</text>" +
    "<text class='edge-word' x='0' y='" + n3(H + 0.05) + "' text-anchor='middle' font-size='0.6' font-weight='700' fill='#111'>" + esc(T("rear")) + "</text>" + scaleBar(H);
  if (cur) s += band();
  P.forEach(([x, y], i) => {
    const hot = i === gov, lx = x < 0 ? -H + 0.1 : H - 0.1, ly = y < 0 ? y - 1.2 : y + 1.1;
    const f = cur && (cur.min_support_force_n || [])[i] != null ? T("minForce", { f: kN(cur.min_support_force_n[i]) }) : "";
    s += "<circle class='sup' cx='" + n3(x) + "' cy='" + n3(y) + "' r='" + RING_M + "' fill='none' stroke='" + (hot ? "#b00020" : "#111") + "' stroke-width='" + (hot ? 0.2 : 0.08) +
      "'/><text class='sup-label' x='" + n3(lx) + "' y='" + n3(ly) + "' font-size='0.5' text-anchor='" + (x < 0 ? "start" : "end") + "' fill='" + (hot ? "#b00020" : "#111") +
      "' font-weight='" + (hot ? 800 : 600) + "'><tspan x='" + n3(lx) + "'>S" + i + " " + esc(posName(i)) + "</tspan>" +
      (f ? "<tspan x='" + n3(lx) + "' dy='0.6'>" + esc(f) + "</tspan>" : "") + (f && hot ? "<tspan x='" + n3(lx) + "' dy='0.6'>" + esc(T("governs")) + "</tspan>" : "") + "</text>";
  });
  const [kx, ky] = dir(th0 + 180, back), [fx, fy] = dir(th0 + 180, p.boom_foot_behind_axis_m);
  const [wx, wy] = dir(th0 + 180, back + 0.75);
  s += "<circle id='counterweight' cx='" + n3(kx) + "' cy='" + n3(ky) + "' r='0.3' fill='#555' stroke='#111' stroke-width='0.06'/><text id='cw-label' x='" + n3(wx) + "' y='" + n3(wy + 0.15) +
    "' font-size='0.42' text-anchor='middle' fill='#111'>" + esc(T("cwWord")) + "</text>";
  const R = Math.min(3.6, H - 2), n = Math.max(2, Math.ceil(Math.abs(amt) / 5)), pts = [];
  for (let k = 0; k <= n; k++) pts.push(dir(th0 + amt * k / n, R).map(n3).join(","));
  if (amt) {
    const [ex, ey] = dir(th0 + amt, R), [tx, ty] = dir(th0 + amt + 90 * Math.sign(amt), 0.6), [nx, ny] = dir(th0 + amt, 0.35);
    s += "<polyline points='" + pts.join(" ") + "' fill='none' stroke='#0b5cad' stroke-width='0.14' stroke-dasharray='0.3 0.15'/><polygon fill='#0b5cad' points='" +
      [[ex + tx, ey + ty], [ex + nx, ey + ny], [ex - nx, ey - ny]].map((q) => q.map(n3).join(",")).join(" ") + "'/>";
  }
  const edge = H - 1.3, r = radius > 0 ? radius : null, reach = Math.min(r || edge, edge), [bx, by] = dir(th0, reach); // to the hook, or to the drawing's edge
  s += "<line x1='" + n3(fx) + "' y1='" + n3(fy) + "' x2='" + n3(bx) + "' y2='" + n3(by) + "' stroke='#e0a100' stroke-width='0.5' stroke-linecap='round'/>" +
    "<line id='boom-line' x1='" + n3(fx) + "' y1='" + n3(fy) + "' x2='" + n3(bx) + "' y2='" + n3(by) + "' stroke='#111' stroke-width='0.08'/>" +
    (r && r <= edge ? "<circle id='hook' cx='" + n3(bx) + "' cy='" + n3(by) + "' r='0.2' fill='#111'/>" // the hook to scale, or an arrow: it lies beyond the drawing
      : "<polygon fill='#111' points='" + [dir(th0, reach + 0.5), dir(th0 + 90, 0.35).map((v, k) => v + [bx, by][k]), dir(th0 - 90, 0.35).map((v, k) => v + [bx, by][k])].map((q) => q.map(n3).join(",")).join(" ") + "'/>") +
    "<path id='centre' d='M-0.35 0H0.35M0 -0.35V0.35' stroke='#111' stroke-width='0.1'/><circle r='0.15' fill='none' stroke='#111' stroke-width='0.06'/>" +
    boomLabel(bx, by, r) + "</svg>";
  $("view").innerHTML = "<p class='lbl'>" + esc(T("topView")) + "</p>" + s + "<p class='muted' id='view-note'>" + esc(T("viewData")) + "</p>" + (cur && cur.max_load_kg > 0 ? aroundText() : "");
  placeBoomLabel(bx, by);
}

async function loadCrane() { // the first crane of the catalogue and its parameter set
  try {
    const list = await api("cranes"), id = list.ok && list.data.length ? list.data[0].id : null;
    const r = id ? await api("cranes/" + encodeURIComponent(id)) : null;
    if (r && r.ok) {
      const p = {};
      for (const [k, v] of Object.entries(r.data.parameters)) p[k] = v.value;
      crane = { id: r.data.id, name: r.data.name, version: r.data.version, p };
    } else crane = null;
  } catch (e) { crane = null; }
}

async function loadAround(body) {
  if (aroundCtrl) aroundCtrl.abort();
  const mine = new AbortController();
  aroundCtrl = mine; around = { pending: true }; draw();
  try {
    const r = await api("capacity-around", { ...body, motion_step_deg: 30 }, mine.signal);
    around = r.ok ? r.data : { error: r.data && Array.isArray(r.data.detail) && r.data.detail.length
      ? msgHtml(plain(r.data.detail[0], ...fieldFor(r.data.detail[0].field).slice(1))) : msgHtml(failureWords(r)) }; // html
  } catch (e) {
    around = e.name === "AbortError" ? null : { error: T("noService") };
  }
  if (aroundCtrl === mine) aroundCtrl = null;
  draw();
}

function polar(points, top) { // capacity as the distance from the slewing axis: bandR[0] (none) to bandR[1] (top)
  return points.map((q) => dir(q.slew_deg, polarR(q.max_load_kg, top)).map(n3).join(",")).join(" ");
}
const polarR = (kg, top) => bandR[0] + (bandR[1] - bandR[0]) * Math.min(kg, top) / top;

function band() {
  if (!around || !around.motion_band) return "";
  const top = Math.max(...around.static_hold.map((q) => Math.min(q.max_load_kg, around.capacity_kg)), 1);
  const low = around.motion_band.reduce((m, q) => (q.max_load_kg < m.max_load_kg ? q : m));
  const [mx, my] = dir(low.slew_deg, polarR(low.max_load_kg, top));
  return "<polygon id='band-static' points='" + polar(around.static_hold, top) + "' fill='none' stroke='#555' stroke-width='0.06' stroke-dasharray='0.25 0.15'/>" +
    "<polygon id='band-motion' data-r0='" + n3(bandR[0]) + "' data-r1='" + n3(bandR[1]) + "' points='" + polar(around.motion_band, top) + "' fill='#0b5cad' fill-opacity='0.2' stroke='#0b5cad' stroke-width='0.1'/>" +
    "<polygon id='band-min' fill='#b00020' points='" + [[0, -0.3], [0.3, 0], [0, 0.3], [-0.3, 0]].map(([x, y]) => n3(mx + x) + "," + n3(my + y)).join(" ") + "'/>";
}

const sentence = (w) => w.charAt(0).toUpperCase() + w.slice(1) + (/[.!?]$/.test(w) ? "" : "."); // the API's warnings are clauses

function aroundText() { // on request: a search per sampled angle, seconds of computation
  if (!around) return "<button type='button' id='around-btn' class='tog'>" + esc(T("aroundBtn")) + "</button>";
  if (around.pending) return "<p class='muted' id='around'>" + esc(T("aroundBusy")) + "</p>";
  if (around.error) return "<p class='muted' id='around'>" + esc(T("aroundNone", { why: "\u0000" })).replace("\u0000", around.error) + "</p>";
  const at = (deg) => around.motion_band.find((q) => Math.abs(q.slew_deg - deg) < 1e-6);
  const low = around.motion_band.reduce((m, q) => (q.max_load_kg < m.max_load_kg ? q : m)), smin = around.static_minimum;
  const sides = [[0, "sideRear"], [90, "sideRight"], [180, "sideFront"], [270, "sideLeft"]].filter(([d]) => at(d)).map(([d, k]) => T(k) + " " + L(at(d).max_load_kg)).join(", ");
  return "<p class='lbl' id='around-h'>" + esc(T("aroundH")) + "</p><p id='around'><span class='key'></span>" +
    T("aroundMotion", { kg: "<b>" + esc(L(low.max_load_kg)) + "</b>", where: esc(T(around.angle_is_slew_start ? "whereStart" : "whereBoom")), d: fmt(low.slew_deg, 0) }) +
    esc(sides) + ".<br><span class='key static'></span>" + esc(T("aroundStatic", { kg: L(smin.max_load_kg), d: fmt(smin.slew_deg, 0) })) + "</p><p class='muted'>" +
    esc(T("aroundNote", { step: fmt(around.motion_step_deg, 0), n: around.motion.length, p: around.motion_band.length, c: around.motion_band.length - around.motion.length })) + (around.warnings || []).map((w) => "<br>" + core(sentence(w))).join("") + "</p>";
}

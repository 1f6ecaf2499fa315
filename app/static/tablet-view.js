"use strict";
// The top view: carrier, tyres, outrigger pads, counterweight and boom drawn from the crane's
// parameter set (GET v1/cranes/{id}), front at the top, metres as SVG units; and the capacity
// around the crane as a polar band over it.
let crane; // { id, p: { name: value } } from the API; undefined while loading, null if not available
let around = null, aroundCtrl = null;
const dir = (deg, r) => [r * Math.sin(deg * Math.PI / 180), r * Math.cos(deg * Math.PI / 180)]; // slew 0 = over the rear (+y), + = anticlockwise from above
const n3 = (v) => v.toFixed(3);
const CAB_M = 1.7, TAIL_M = 1.3, TYRE_W_M = 0.45; // drawing only: the parameter set has axles, not the body outline

function supports(sup) { // [x, y] of S0-S3 in metres: x to the right, y towards the rear
  const p = crane.p, k = sup === "tyres" ? "tyre" : "outrigger";
  const fd = p[k + "_front_distance_m"], rd = p[k + "_rear_distance_m"], ft = p[k + "_front_track_m"], rt = p[k + "_rear_track_m"];
  return [[-ft / 2, -fd], [-rt / 2, rd], [rt / 2, rd], [ft / 2, -fd]];
}

function carrier() { // body around the axles, the tyres at their tracks, the cab in front
  const p = crane.p, half = Math.max(p.tyre_front_track_m, p.tyre_rear_track_m) / 2 + TYRE_W_M / 2;
  const top = -p.tyre_front_distance_m - CAB_M, bottom = p.tyre_rear_distance_m + TAIL_M;
  let s = "<rect id='carrier' x='" + n3(-half) + "' y='" + n3(top) + "' width='" + n3(2 * half) + "' height='" + n3(bottom - top) +
    "' rx='0.3' fill='#d5dbe1' stroke='#333' stroke-width='0.06'/><rect x='" + n3(-half) + "' y='" + n3(top) + "' width='" + n3(2 * half) +
    "' height='1.5' fill='#9fb0c0' stroke='#333' stroke-width='0.06'/>";
  supports("tyres").forEach(([x, y]) => {
    s += "<rect class='tyre' x='" + n3(x - TYRE_W_M / 2) + "' y='" + n3(y - 0.5) + "' width='" + TYRE_W_M + "' height='1' rx='0.1' fill='#333'/>";
  });
  return { s, top, bottom };
}

function draw() { // front at the top; the boom's foot and the counterweight where the parameter set puts them
  if (!crane) { $("view").innerHTML = crane === null ? "<p class='muted'>" + esc(T("noGeometry")) + "</p>" : ""; return; }
  const errs = [], sup = $("support").value, type = $("op").value, p = crane.p;
  const th0 = parse("slew0", errs) || 0, amt = type === "slewing" ? (parse("amount", errs) || 0) * Number($("dir").value) : 0;
  const cur = answer && !$("out").classList.contains("stale") ? answer.a : null, gov = cur && HIGHLIGHT.includes(cur.limit) ? supIndex(cur) : -1;
  const P = supports(sup), body = carrier(), radius = parse("radius", errs);
  const title = T("viewTitle", { d: fmt(th0, 0) }) + (amt ? T("viewSlewing", { d: fmt(Math.abs(amt), 0), dir: T(amt > 0 ? "dir_slewing_p" : "dir_slewing_n") }) : "") +
    (gov >= 0 ? T("viewGov", { pad: pad(gov, sup) }) : "");
  let s = "<svg viewBox='-7 -7.2 14 14.4' role='img' aria-labelledby='view-t'><title id='view-t'>" + esc(title) + "</title>" + body.s +
    "<text x='0' y='" + n3(Math.min(body.top - 0.5, -6.4)) + "' text-anchor='middle' font-size='0.6' font-weight='700' fill='#111'>" + esc(T("front")) + "</text>" +
    "<text x='0' y='6.9' text-anchor='middle' font-size='0.6' font-weight='700' fill='#111'>" + esc(T("rear")) + "</text>";
  if (cur) s += band();
  P.forEach(([x, y], i) => {
    const hot = i === gov, lx = x < 0 ? -6.9 : 6.9, ly = y < 0 ? y - 1.2 : y + 1.1;
    const f = cur && (cur.min_support_force_n || [])[i] != null ? T("minForce", { f: kN(cur.min_support_force_n[i]) }) : "";
    const beam = sup === "tyres" ? "" : "<line x1='0' y1='" + n3(y) + "' x2='" + n3(x) + "' y2='" + n3(y) + "' stroke='#333' stroke-width='0.15'/>";
    s += beam + "<circle cx='" + n3(x) + "' cy='" + n3(y) + "' r='0.45' fill='" + (hot ? "#b00020" : "#fff") + "' stroke='" + (hot ? "#b00020" : "#111") +
      "' stroke-width='0.12'/><text x='" + lx + "' y='" + n3(ly) + "' font-size='0.5' text-anchor='" + (x < 0 ? "start" : "end") + "' fill='" + (hot ? "#b00020" : "#111") +
      "' font-weight='" + (hot ? 800 : 600) + "'><tspan x='" + lx + "'>S" + i + " " + esc(posName(i)) + "</tspan>" +
      (f ? "<tspan x='" + lx + "' dy='0.6'>" + esc(f) + "</tspan>" : "") + (f && hot ? "<tspan x='" + lx + "' dy='0.6'>" + esc(T("governs")) + "</tspan>" : "") + "</text>";
  });
  const back = p.boom_foot_behind_axis_m + p.counterweight_behind_foot_m, [kx, ky] = dir(th0 + 180, back), [fx, fy] = dir(th0 + 180, p.boom_foot_behind_axis_m);
  s += "<circle id='counterweight' cx='" + n3(kx) + "' cy='" + n3(ky) + "' r='0.6' fill='#555' stroke='#111' stroke-width='0.06'/>";
  const R = 3.6, n = Math.max(2, Math.ceil(Math.abs(amt) / 5)), pts = [];
  for (let k = 0; k <= n; k++) pts.push(dir(th0 + amt * k / n, R).map(n3).join(","));
  if (amt) {
    const [ex, ey] = dir(th0 + amt, R), [tx, ty] = dir(th0 + amt + 90 * Math.sign(amt), 0.6), [nx, ny] = dir(th0 + amt, 0.35);
    s += "<polyline points='" + pts.join(" ") + "' fill='none' stroke='#0b5cad' stroke-width='0.14' stroke-dasharray='0.3 0.15'/><polygon fill='#0b5cad' points='" +
      [[ex + tx, ey + ty], [ex + nx, ey + ny], [ex - nx, ey - ny]].map((q) => q.map(n3).join(",")).join(" ") + "'/>";
  }
  const reach = Math.min(radius || 5.3, 5.3), [bx, by] = dir(th0, reach); // to the hook's radius, cut short of the labels
  s += "<line x1='" + n3(fx) + "' y1='" + n3(fy) + "' x2='" + n3(bx) + "' y2='" + n3(by) + "' stroke='#e0a100' stroke-width='0.5' stroke-linecap='round'/>" +
    "<line id='boom-line' x1='" + n3(fx) + "' y1='" + n3(fy) + "' x2='" + n3(bx) + "' y2='" + n3(by) + "' stroke='#111' stroke-width='0.08'/><circle r='0.55' fill='#111'/>" +
    "<text x='" + (bx * 1.1).toFixed(2) + "' y='" + (by * 1.1 + 0.2).toFixed(2) + "' font-size='0.5' text-anchor='middle' fill='#111' font-weight='700'>" +
    esc(T("boomWord")) + "</text></svg>";
  $("view").innerHTML = "<p class='lbl'>" + esc(T("topView")) + "</p>" + s + (cur && cur.max_load_kg > 0 ? aroundText() : "");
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
    around = r.ok ? r.data : { error: detailText(r) };
  } catch (e) {
    around = e.name === "AbortError" ? null : { error: T("noService") };
  }
  if (aroundCtrl === mine) aroundCtrl = null;
  draw();
}

function polar(points, top) { // capacity as the distance from the slewing axis: 1.2 (none) to 5.6 (top)
  return points.map((q) => dir(q.slew_deg, 1.2 + 4.4 * Math.min(q.max_load_kg, top) / top).map(n3).join(",")).join(" ");
}

function band() {
  if (!around || !around.motion_band) return "";
  const top = Math.max(...around.static_hold.map((q) => Math.min(q.max_load_kg, around.capacity_kg)), 1);
  const low = around.motion_band.reduce((m, q) => (q.max_load_kg < m.max_load_kg ? q : m));
  const [mx, my] = dir(low.slew_deg, 1.2 + 4.4 * low.max_load_kg / top);
  return "<polygon id='band-static' points='" + polar(around.static_hold, top) + "' fill='none' stroke='#555' stroke-width='0.06' stroke-dasharray='0.25 0.15'/>" +
    "<polygon id='band-motion' points='" + polar(around.motion_band, top) + "' fill='#0b5cad' fill-opacity='0.2' stroke='#0b5cad' stroke-width='0.1'/>" +
    "<polygon id='band-min' fill='#b00020' points='" + [[0, -0.3], [0.3, 0], [0, 0.3], [-0.3, 0]].map(([x, y]) => n3(mx + x) + "," + n3(my + y)).join(" ") + "'/>";
}

function aroundText() { // on request: a search per sampled angle, seconds of computation
  if (!around) return "<button type='button' id='around-btn' class='tog'>" + esc(T("aroundBtn")) + "</button>";
  if (around.pending) return "<p class='muted' id='around'>" + esc(T("aroundBusy")) + "</p>";
  if (around.error) return "<p class='muted' id='around'>" + esc(T("aroundNone", { why: around.error })) + "</p>";
  const at = (deg) => around.motion_band.find((q) => Math.abs(q.slew_deg - deg) < 1e-6);
  const low = around.motion_band.reduce((m, q) => (q.max_load_kg < m.max_load_kg ? q : m)), smin = around.static_minimum;
  const sides = [[0, "sideRear"], [90, "sideRight"], [180, "sideFront"], [270, "sideLeft"]].filter(([d]) => at(d)).map(([d, k]) => T(k) + " " + L(at(d).max_load_kg)).join(", ");
  return "<p class='lbl' id='around-h'>" + esc(T("aroundH")) + "</p><p id='around'><span class='key'></span>" +
    T("aroundMotion", { kg: "<b>" + esc(L(low.max_load_kg)) + "</b>", where: esc(T(around.angle_is_slew_start ? "whereStart" : "whereBoom")), d: fmt(low.slew_deg, 0) }) +
    esc(sides) + ".<br><span class='key static'></span>" + esc(T("aroundStatic", { kg: L(smin.max_load_kg), d: fmt(smin.slew_deg, 0) })) + "</p><p class='muted'>" +
    esc(T("aroundNote", { step: fmt(around.motion_step_deg, 0), n: around.motion.length })) + (around.warnings || []).map((w) => " " + esc(w)).join("") + "</p>";
}

"use strict";
// The answer in plain words: what limits it, the mats to use, the inputs it answers.
const HIGHLIGHT = ["lift-off", "ground-bearing", "unstable", "hoisting-factor"]; // limits that a pad governs
const kPa = (a, i) => fmt((a.allowable_pressure_kpa || [])[i] ?? a.ground_allowable_kpa, 0) + " kPa";
const worstMat = (a) => { const n = a.mat_area_needed_m2 || []; return n.length ? n.indexOf(Math.max(...n)) : -1; };
const supIndex = (a) => (a.governing_support ? +a.governing_support.slice(1) : -1);

function limitWords(a, sup) {
  const g = supIndex(a), m = ((a.inputs || {}).ground || {}).mat_area_m2 ?? (answer && answer.req.ground.mat_area_m2);
  if (a.limit === "capacity") return T("limCapacity", { kg: L(a.static_limits.capacity_kg) });
  if (a.limit === "structure") return T("limStructure");
  if (a.limit === "reach") return T("limReach");
  if (a.limit === "hoisting-factor") return T("limHoist", { f: a.hoisting_factor_en13001_hc2 ? " " + fmt(a.hoisting_factor_en13001_hc2) : "" });
  if (a.limit === "validated-range") return T("limRange");
  if (a.limit === "ground-bearing" && g >= 0) return T("limGround", { pad: pad(g, sup), kpa: kPa(a, g) });
  if (a.limit === "ground-bearing") {
    const w = worstMat(a);
    return T(m == null ? "limGroundSelfBare" : "limGroundSelfMats") + (w >= 0 ? T("limGroundSelfWhere", { pad: pad(w, sup), kpa: kPa(a, w) }) : "");
  }
  if (!a.governing_support && a.limit !== "unstable") return T("limOther", { limit: T(LIMIT_KEYS[a.limit] || "cOther") });
  if (a.limit === "unstable") return T("limUnstable") + (g >= 0 ? T("limUnstableWhere", { pad: pad(g, sup) }) : "");
  return T(sup === "tyres" ? "limLiftTyre" : "limLiftPad", { pad: pad(g, sup) });
}

function matAdvice(a, sup, req) { // when the ground governs: square mats that bear the planned load, or what the outriggers alone would hold
  const n = a.mat_area_needed_m2 || [], w = worstMat(a);
  if (a.limit !== "ground-bearing" || sup === "tyres" || w < 0) return "";
  const top = n[w], side = fmtFixed(Math.ceil(Math.sqrt(top) * 10) / 10, 1);
  const plan = req.planned_load_kg, bears = a.mat_area_load_kg ?? a.lift_off_only_max_load_kg; // the load the API sized the mats for
  const aim = plan != null && bears === plan ? T("aimPlanned", { kg: L(plan) })
    : bears == null ? T("aimLoad") : plan != null ? T("aimOutriggersPlan", { kg: L(bears), plan: L(plan) }) : T("aimOutriggers", { kg: L(bears) });
  const words = top > 9 ? T("matsTooSmall", { aim }) : T("matsUse", { area: fmtFixed(Math.ceil(top * 100) / 100, 2), side, aim, pad: pad(w, sup) });
  return "<p class='box' id='mats-advice'>" + esc(words + " " + T("matsAgain")) + "</p>";
}

function envelopeLine(a) {
  const nom = a.nominal_max_load_kg;
  if (nom == null || a.limit === "unstable" || !(a.max_load_kg > 0)) return "";
  const cost = nom > 0 ? (1 - a.max_load_kg / nom) * 100 : 0;
  return "<p class='for' id='env'>" + esc(T("nominalLine", { kg: L(nom), words: cost > 0.05 ? T("envCosts", { pc: fmt(cost, 1) }) : T("envFree") })) + "</p>";
}

function opWords(o) { // "slewing 120° anticlockwise at 0.07 rad/s"
  const s = OPS[o.type];
  if (!s) return T("noMotion");
  const v = o[s[0]];
  return T("op_w_" + o.type) + " " + fmt(Math.abs(v)) + (s[1] === "°" ? "" : " ") + s[1] + " " + T("dir_" + o.type + (v < 0 ? "_n" : "_p")) +
    (o[s[3]] ? " " + T("at") + " " + fmt(o[s[3]], 4) + " " + s[4] : "") +
    (o.ramp_s != null ? ", " + T("rampW", { s: fmt(o.ramp_s, 1) }) : "") + (o.start_s ? ", " + T("startW", { s: fmt(o.start_s, 1) }) : "");
}

function caseWords(c) { // the uncertainty case from its ground and parameters (its label is the core's English)
  const cp = c.compressibility_mn_per_m3 || [], p = c.parameters || {}, k = "chassis_torsion_stiffness_n_m_per_rad", tw = "levelling_twist_rad", ch = "outrigger_stiffness_n_per_m";
  const parts = [cp.length && cp.every((x) => x === cp[0]) ? T("caseGround", { c: fmt(cp[0], 2) }) : T("casePads", { c: cp.map((x) => fmt(x, 2)).join(" / ") })];
  if (c.emergency_stop_s != null) parts.push(T("caseStop", { s: fmt(c.emergency_stop_s, 1) }));
  if (!Object.keys(p).length) return parts.concat(T("caseNominal")).join("; ");
  if (k in p) parts.push(T("caseTorsion", { k: fmt(p[k] / 1e6, 1), tw: (p[tw] > 0 ? "+" : "") + fmt((p[tw] || 0) * 1000, 1) }));
  if (ch in p) parts.push(T("caseOutrigger", { c: fmt(p[ch] / 1e6, 0) }));
  const others = Object.keys(p).filter((n) => n !== k && n !== tw && n !== ch).length;
  if (others) parts.push(T("caseOthers", { n: others }));
  return parts.join("; ");
}

function groundWords(g, sup) {
  const one = (x) => x && typeof x === "object" ? (x.min === x.max ? fmt(x.min, 2) : fmt(x.min, 2) + "–" + fmt(x.max, 2)) : fmt(x, 2); // a number or a range
  const c = g.compressibility_mn_per_m3, all = [].concat(c ?? []).map(one), cs = all.length && all.every((x) => x === all[0]) ? all[0] : all.join(" / ");
  const m = [].concat(g.mat_area_m2 ?? []), side = (x) => fmt(Math.sqrt(x), 2) + " m";
  const mats = sup === "tyres" ? "" : !m.length ? ", " + T("barePads") : m.every((x) => x === m[0])
    ? ", " + T("matsEcho", { s: side(m[0]), a: fmt(m[0], 2) }) : ", " + T("matsList", { a: m.map((x) => fmt(x, 2)).join(" / ") });
  const cls = g.ground_class ? gcName(g.ground_class) + (g.allowable_kpa ? " (" + T("allowableKpa", { kpa: fmt(g.allowable_kpa, 0) }) + ")" : "") + ", " : T("noClass") + ", ";
  return cls + (cs ? cs + " MN/m³" : "") + mats;
}

function echo(a, req) { // the inputs this answer answers, from the service's normalised copy when present
  const i = a.inputs || {}, g = i.ground || req.ground, ops = i.operations || [].concat(req.operation), sup = i.support || req.support;
  const op = ops.map(opWords).join(" + "), none = ops.every((o) => !OPS[o.type]);
  return T("echo", { r: fmt(i.radius_m ?? req.radius_m), b: fmt(i.boom_length_m ?? req.boom_length_m), sup: T("on_" + sup), ground: groundWords(g, sup),
    op, from: T(none ? "boomAt" : "fromBoomAt"), s: fmt(i.slew_start_deg ?? req.slew_start_deg ?? 0, 1) });
}
const gcName = (n) => STR["gc_" + n] || n; // the API's class names, translated where the table has them

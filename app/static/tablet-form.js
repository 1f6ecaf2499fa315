"use strict";
// The form: the request it makes (one operation, or a list of two performed together), its
// labels per motion, and errors in plain words next to their field.
const OPS = { // amount key, unit, default (signed), speed key, speed unit; labels: amt_<type>, dir_<type>_p/_n
  slewing: ["angle_deg", "°", 120, "speed_rad_per_s", "rad/s"], luffing: ["angle_deg", "°", -10, "speed_rad_per_s", "rad/s"],
  hoisting: ["distance_m", "m", 1, "speed_m_per_s", "m/s"], telescoping: ["distance_m", "m", 1, "speed_m_per_s", "m/s"],
  driving: ["distance_m", "m", 5, "speed_m_per_s", "m/s"], static: null };
const opInfo = (type) => OPS[type] || null;
const NAMES = { radius: ["nRadius", "m"], boom: ["nBoom", "m"], c: ["nC", "MN/m³"], gclass: ["gclass", ""],
  c0: ["nC0", "MN/m³"], c1: ["nC1", "MN/m³"], c2: ["nC2", "MN/m³"], c3: ["nC3", "MN/m³"],
  slew0: ["nSlew0", "°"], reserve: ["nReserve", "kN", 1000], slopeL: ["nSlopeL", "°"], slopeT: ["nSlopeT", "°"], rope: ["nRope", "m"],
  support: ["support", ""], op: ["motion", ""], onground: ["nOnGround", ""], matside: ["nMatArea", "m²"], mats: ["nMats", ""] };
let mode = "class";

function operation(errs, type, n) { // one operation object; n: "" (the first motion) or "2" (the second); empty fields: the API's defaults
  const spec = opInfo(type), o = { type };
  if (!spec) return o;
  const amount = need("amount" + n, parse("amount" + n, errs), errs, "amt_" + type);
  o[spec[0]] = amount === null ? null : Math.abs(amount) * Number($("dir" + n).value);
  const speed = parse("speed" + n, errs), ramp = parse("ramp" + n, errs), start = parse("start" + n, errs);
  if (speed !== null) o[spec[3]] = speed; // the API checks the ranges (speed against the crane's drive) and names the field
  if (ramp !== null) o.ramp_s = ramp;
  if (start !== null) o.start_s = start;
  if (type === "hoisting" && !n) o.load_on_ground = $("onground").checked;
  return o;
}

function situation(errs) { // what the max-load and load-chart requests share: crane, ground, operation, support...
  const ground = {};
  if ($("gclass").value) ground.ground_class = $("gclass").value;
  if (mode === "one") ground.compressibility_mn_per_m3 = need("c", parse("c", errs), errs, "nC");
  if (mode === "four") ground.compressibility_mn_per_m3 = ["c0", "c1", "c2", "c3"].map((id) => need(id, parse(id, errs), errs, "nC"));
  if (mode === "class" && !ground.ground_class) errs.push(["gclass", T("errClass")]);
  if ($("support").value === "outriggers" && $("mats").value === "square") { // sent as the area of a square mat, m²
    const side = need("matside", parse("matside", errs), errs, "nMatSide"), area = side === null ? null : Math.round(side * side * 1e4) / 1e4;
    if (area !== null && (area < 0.05 || area > 9)) errs.push(["matside", T("errMatSide")]);
    else if (area !== null) ground.mat_area_m2 = area;
  }
  let op = operation(errs, $("op").value, "");
  if (second()) op = [op, operation(errs, $("op2").value, "2")]; // the API's list form: performed together
  const body = { crane: crane ? crane.id : undefined, ground, operation: op, support: $("support").value,
    slew_start_deg: parse("slew0", errs) || 0,
    slope: { longitudinal_deg: parse("slopeL", errs) || 0, transverse_deg: parse("slopeT", errs) || 0 },
    reserve: { force_n: (parse("reserve", errs) || 0) * 1000 } };
  const rope = parse("rope", errs);
  if (rope !== null) body.rope_length_m = rope;
  return body;
}

function request(errs) { // the max-load request
  const s = situation(errs), body = { radius_m: need("radius", parse("radius", errs), errs, "nRadius"),
    boom_length_m: need("boom", parse("boom", errs), errs, "nBoom"), ...s };
  const plan = parse("planned", errs); // the planned load aims the mat advice when the ground governs
  if (plan !== null) body.planned_load_kg = kgUnit ? plan : Math.round(plan * 10000) / 10;
  return body;
}

const second = () => $("op2-on").checked && !!opInfo($("op").value) && !!opInfo($("op2").value);

function setMode(m) {
  mode = m;
  for (const b of $("cmode").children) b.setAttribute("aria-pressed", String(b.dataset.mode === m));
  $("g-one").hidden = m !== "one"; $("g-four").hidden = m !== "four"; $("c-hint").hidden = m === "class";
}

function opLabels() { // the labels that follow the chosen motions (and the language)
  const type = $("op").value, spec = opInfo(type);
  if (spec) {
    $("amount-l").textContent = T("amt_" + type) + " (" + spec[1] + ")";
    $("dir").options[0].textContent = T("dir_" + type + "_p"); $("dir").options[1].textContent = T("dir_" + type + "_n");
    $("speed-l").textContent = T("speedL", { unit: spec[4] }); $("dir-l").textContent = T(type === "slewing" ? "dirSlew" : "dir");
  }
  const t2 = $("op2").value, s2 = opInfo(t2), keep = t2;
  $("op2").innerHTML = Object.keys(OPS).filter((k) => OPS[k] && k !== type && k !== "driving") // driving is on tyres alone
    .map((k) => "<option value='" + k + "'>" + esc(T("op_" + k)) + "</option>").join("");
  if ([...$("op2").options].some((o) => o.value === keep)) $("op2").value = keep;
  const t = $("op2").value, s = opInfo(t);
  if (s) {
    $("amount2-l").textContent = T("amt_" + t) + " (" + s[1] + ")";
    $("dir2").options[0].textContent = T("dir_" + t + "_p"); $("dir2").options[1].textContent = T("dir_" + t + "_n");
    $("dir2-l").textContent = T(t === "slewing" ? "dirSlew" : "dir"); $("speed2-l").textContent = T("speedL", { unit: s[4] });
    $("amount2").dataset.max = t === "slewing" ? "360" : "80";
    if (t !== keep || !s2) { $("amount2").value = numIn(Math.abs(s[2])); $("dir2").value = s[2] < 0 ? "-1" : "1"; $("speed2").value = ""; }
  }
  if (!spec) $("op2-on").checked = false; // a hold has no second motion
  $("op2-on").disabled = !spec; $("op2-fields").hidden = !$("op2-on").checked; $("timing1").hidden = !spec;
}

function setOp() {
  const type = $("op").value, spec = opInfo(type);
  $("op-fields").hidden = !spec; $("f-ground").hidden = type !== "hoisting";
  if (spec) {
    $("amount").value = numIn(Math.abs(spec[2])); $("amount").dataset.max = type === "slewing" ? "360" : "80";
    $("dir").value = spec[2] < 0 ? "-1" : "1"; $("speed").value = "";
  }
  if (type === "driving") $("support").value = "tyres";
  opLabels(); matUi();
}

function matUi() {
  const out = $("support").value === "outriggers";
  $("f-mats").hidden = !out; $("f-mat").hidden = !out || $("mats").value !== "square";
}

function fieldFor(path) { // API field path (body.operation[1].ramp_s or operation.1.ramp_s) -> [input id, name, unit, scale]
  const f = path.replace(/^body\.?/, "").replace(/\[(\d+)\]/g, ".$1"), p = f.match(/^ground\.compressibility_mn_per_m3\.(\d)$/);
  const o = f.match(/^operation(?:\.(\d))?\.(\w+)$/);
  let id = { radius_m: "radius", boom_length_m: "boom", "ground.ground_class": "gclass", ground: mode === "class" ? "gclass" : mode === "one" ? "c" : "c0",
    "ground.compressibility_mn_per_m3": mode === "one" ? "c" : "c0", slew_start_deg: "slew0", rope_length_m: "rope", "slope.longitudinal_deg": "slopeL",
    "slope.transverse_deg": "slopeT", "reserve.force_n": "reserve", support: "support", planned_load_kg: "planned" }[f] ||
    (p ? "c" + p[1] : /^ground\.mat_area_m2/.test(f) ? "matside" : null);
  if (id === "planned") return [id, T("nPlanned"), kgUnit ? "kg" : "t", kgUnit ? 1 : 1000];
  const two = !!o && o[1] === "1" && second(), n = two ? "2" : "", type = two ? $("op2").value : $("op").value, spec = opInfo(type);
  const of = (name) => (two ? T("nOf2", { name }) : name); // "Ramp time of the second motion"
  if (!id && spec && o) {
    const k = o[2], part = k === spec[0] ? "amount" : k === spec[3] ? "speed" : k === "ramp_s" ? "ramp" : k === "start_s" ? "start" : null;
    if (part) return [part + n, of(T({ amount: "amt_" + type, speed: "nSpeed", ramp: "nRamp", start: "nStart" }[part])),
      { amount: spec[1], speed: spec[4], ramp: "s", start: "s" }[part], 1];
    id = k === "load_on_ground" && !two ? "onground" : "op" + n;
  }
  if (!id && /^operation/.test(f)) id = "op";
  const nm = NAMES[id] || [null, ""];
  return [id, nm[0] ? T(nm[0]) : T("nInput"), nm[1], nm[2] || 1]; // a field the page has no name for: its path in the core's words (plain)
}

const NUMBER = "(-?\\d+(?:\\.\\d+)?(?:e[+-]?\\d+)?)";
function plain(d, name, unit, scale) { // the API's 422 item in plain words: its range (numbers) in the page's words, other text as the core wrote it
  const g = /ground_class$/.test(d.field || "") && /^alone:/.test(d.allowed || "") && classes.find((c) => c.name === d.value);
  const checked = /validated range (\S+) to (\S+) MN\/m3/.exec(d.message || ""); // the model's range, as the core wrote it
  if (g && checked) return T("errClassRange", { cls: gcName(g.name), range: classCp(g), lo: fmt(checked[1], 1), hi: fmt(checked[2], 1) }); // a class alone whose range the model was not checked for
  const u = unit ? " " + unit : "", r = new RegExp(NUMBER + " (<=?) \\w+ <= " + NUMBER + "$").exec(d.allowed || "");
  if (r) return T(r[2] === "<" ? "errAbove" : "errBetween", { name, lo: fmt(r[1] / scale, 4), hi: fmt(r[3] / scale, 4), u });
  const reach = new RegExp("^" + NUMBER + " to " + NUMBER + " m at boom_length_m=" + NUMBER + " with this load$").exec(d.allowed || "");
  if (reach && /not reachable/.test(d.message || "")) return T("errReach", { name, lo: fmt(reach[1]), hi: fmt(reach[2]), b: fmt(reach[3]) });
  const span = new RegExp("^" + NUMBER + " to " + NUMBER + "(?: (\\S+))?$").exec(d.allowed || ""); // "0.1 to 30 s", in the field's own unit
  if (span && scale === 1 && (!span[3] || span[3] === unit)) return T("errBetween", { name, lo: fmt(span[1], 4), hi: fmt(span[2], 4), u });
  const m = String(d.message || "").replace(/^Value error, /, ""), at = name === T("nInput") && d.field ? d.field + ": " : "";
  const said = at + m + (d.allowed ? " (" + d.allowed + ")" : "");
  return { h: esc(T("errRefused", { name })) + (said.trim() ? " " + core(said) : "") };
}

function clearErrors(scope) {
  (scope || document).querySelectorAll("[aria-invalid]").forEach((e) => { e.removeAttribute("aria-invalid"); e.setAttribute("aria-describedby", e.dataset.desc || ""); });
  (scope || document).querySelectorAll(".err").forEach((e) => e.remove());
  if (!scope || scope === $("form")) $("formerr").hidden = true;
}

function fieldError(id, msg) { // the message right under its field, tied to it by aria-describedby
  const el = $(id), box = el && el.closest("details");
  if (box) box.open = true;
  if (!el || el.offsetParent === null) return false;
  if (!el.hasAttribute("aria-invalid")) el.dataset.desc = el.getAttribute("aria-describedby") || "";
  const old = $(id + "-err");
  if (old) { old.innerHTML += " " + msgHtml(msg); return true; }
  const p = document.createElement("p");
  p.className = "err"; p.id = id + "-err"; p.innerHTML = msgHtml(msg);
  (el.closest(".check") || el).insertAdjacentElement("afterend", p);
  el.setAttribute("aria-invalid", "true"); el.setAttribute("aria-describedby", (el.dataset.desc + " " + p.id).trim());
  return true;
}

function showErrors(list, general, box) { // list: [input id, message]; focus and scroll to the first
  const target = box || $("formerr"), rest = list.filter(([id, msg]) => !fieldError(id, msg)).map((e) => e[1]).concat(general || []);
  if (rest.length) { target.innerHTML = "<b>" + esc(T("notCalculated")) + "</b> " + rest.map(msgHtml).join(" "); target.hidden = false; }
  const scope = target.closest("form, section") || document, first = scope.querySelector("[aria-invalid=true]") || target;
  first.scrollIntoView({ block: "center" }); first.focus({ preventScroll: true });
}

"use strict";
// The answer at a glance, its evidence one tap away, the planned load's utilisation, the plan header.
let answer = null; // { a: the API's answer, req: the request it answers }

function padRows(a, sup) {
  const allow = a.ground_allowable_kpa, pk = a.peak_support_force_n || [], pr = a.pad_pressure_kpa || [], hold = a.hold_min_support_force_n || [];
  const t = a.min_support_force_time_s || [], ang = a.min_support_force_slew_deg || [], lo = a.min_support_force_n || [], al = a.allowable_pressure_kpa || [];
  const need = a.limit === "ground-bearing" ? a.mat_area_needed_m2 || [] : [];
  const cell = (key, html) => "<td role='cell' data-l='" + esc(T(key)) + "'>" + html + "</td>"; // data-l: its column, shown above it on a phone
  return POS.map((p, i) => "<tr role='row'><th scope='row' role='rowheader'>S" + i + " " + esc(posName(i)) + "</th>" +
    cell("colLowest", (lo[i] != null ? fmt(lo[i] / 1000, 1) : "–") + (t[i] != null ? "<br>" + esc(T("atTime", { s: fmt(t[i], 1) })) : "") + (ang[i] != null ? ", " + fmt(ang[i], 0) + "°" : "")) +
    cell("colHeld", hold[i] != null ? fmt(hold[i] / 1000, 1) : "–") + cell("colPeak", pk[i] != null ? fmt(pk[i] / 1000, 1) : "–") +
    cell("colPressure", (pr[i] != null ? fmt(pr[i], 0) : "–") + (al[i] != null ? " / " + fmt(al[i], 0) : "") + " kPa" +
    (need[i] != null ? "<br><b>" + esc(T("matAtLeast", { v: fmtFixed(Math.ceil(need[i] * 100) / 100, 2) + " m²" })) + "</b>"
      : allow && pr[i] > allow ? "<br><b>" + esc(T("matAtLeast", { v: mat(pk[i], allow) + " m" })) + "</b>" : "")) + "</tr>").join("");
}

function limitRows(a, sup) {
  const s = a.static_limits, w = T(sup === "tyres" ? "wheel" : "padWord");
  const rows = [[T("rLiftOff"), s.lift_off_kg == null ? T("noneAtAnyLoad") : L(s.lift_off_kg) + ", " + pad(+s.lift_off_support.slice(1), sup) + ", " + T("boomAtDeg", { d: fmt(s.lift_off_slew_deg, 0) })],
    [T("rTipping"), s.tipping_kg == null ? T("none") : L(s.tipping_kg) + ", " + T("boomAtDeg", { d: fmt(s.tipping_slew_deg, 0) })],
    [T("rAsme", { pc: fmt(s.asme_fraction * 100, 0) }), L(s.rated_asme_kg)], [T("rCapacity"), L(s.capacity_kg)]];
  if (s.structural_kg != null) rows.push([T("rStrength"), L(s.structural_kg)]);
  if (a.lift_off_only_max_load_kg != null) rows.push([T("rOutriggersAlone"), L(a.lift_off_only_max_load_kg)]);
  if (a.dynamic_factor_support != null) rows.push([T("rDynamic", { w }), fmt((a.dynamic_factor_support - 1) * 100, 1) + " %"]);
  if (a.hoisting_factor_simulated != null) rows.push([T("rHoistFactor"), fmt(a.hoisting_factor_simulated) + "; " + fmt(a.hoisting_factor_en13001_hc2)]);
  if (a.governing_case) rows.push([T("rCase"), caseWords(a.governing_case)], [T("rCaseLabel"), { h: core(a.governing_case.label, true) }]);
  if (a.nominal_max_load_kg != null) rows.push([T("rNominal"), L(a.nominal_max_load_kg)]);
  return rows;
}

function simsWords(a, sup) {
  const b = a.bracket_kg || [a.max_load_kg, null], w = T(sup === "tyres" ? "wheel" : "padWord"), gb = a.limit === "ground-bearing";
  const gp = a.governing_support ? pad(supIndex(a), sup) : T("firstSupport");
  const why = T({ structure: "whyStructure", reach: "whyReach", "hoisting-factor": "whyHoist", "validated-range": "whyRange" }[a.limit] || "whyCapacity");
  const head = a.simulations > 0 ? T((a.cases || []).length > 1 ? "simsCases" : "sims", { n: a.simulations, c: (a.cases || []).length }) + " " : ""; // over a box most runs are its cases, not other loads
  if (!(a.max_load_kg > 0) && !(a.probes || []).length) return head + T("simsStatic"); // the empty hook's statics decided: nothing was simulated there
  if (a.limit === "unstable") return head + T("simsUnstable", { w });
  if (gb && !(a.max_load_kg > 0)) return head + T("simsGroundNone");
  return head + T(gb ? "simsKeptGround" : "simsKept", { kg: L(b[0]), w }) +
    (b[1] != null ? T(gb ? "simsOverGround" : "simsLifted", { kg: Lup(b[1]), pad: gp }) : T("simsNoHeavier", { why }));
}

function evidence(a, sup) {
  const lo = a.min_support_force_n || [], v = a.versions || {}, w = T(sup === "tyres" ? "wheel" : "padWord");
  const meta = [esc(v.crane_id), esc(T("vParams", { v: v.parameter_set_version })), esc(T("vModel", { v: "\u0000" })).replace("\u0000", "<span lang='en'>" + esc(v.model_variant) + "</span>"),
    esc(T("vCode", { v: v.code_version }))].join(", ") + esc((a.cached ? ", " + T("fromCache") : "") + (a.elapsed_s != null ? ", " + T("computedIn", { s: fmt(a.elapsed_s, 1) }) : ""));
  return "<details><summary>" + esc(T("evidence")) + "</summary><p>" + esc(simsWords(a, sup)) + "</p>" + plotButton(a) +
    "<p class='lbl' id='pads-h'>" + esc(T(lo.length ? "forcesHead" : "noLoadHead")) + "</p><table id='pads' role='table' aria-labelledby='pads-h'><tr role='row'>" + [w, T("colLowest"), T("colHeld"), T("colPeak"), T("colPressure")]
    .map((h) => "<th scope='col' role='columnheader'>" + esc(h) + "</th>").join("") + "</tr>" + padRows(a, sup) + "</table><table class='limits'>" + limitRows(a, sup).map((r) => "<tr><th scope='row'>" + esc(r[0]) + "</th><td>" + msgHtml(r[1]) + "</td></tr>").join("") +
    "</table><p class='muted'>" + meta + "</p></details>";
}

function warnings(a) { // the API's warnings: its pad-pressure lines replaced by one line the page composes from the numbers, the rest as the core wrote them
  const gb = a.limit === "ground-bearing", ws = (a.warnings || []).filter((w) => !(gb && /pad pressure|^ground bearing governs/.test(w))); // the mat advice says it
  const pp = ws.filter((w) => /pad pressure/.test(w)), allow = a.ground_allowable_kpa, pk = a.pad_pressure_kpa || [];
  const over = pk.map((p, i) => i).filter((i) => allow && pk[i] > allow), worst = Math.max(...(a.peak_support_force_n || [0]));
  const mine = pp.length && over.length ? [T("overPressure", { kpa: fmt(allow, 0), where: over.map((i) => posName(i) + " (S" + i + ")").join(", "),
    top: fmt(Math.max(...pk), 0), side: mat(worst, allow) })] : [];
  return mine.map((w) => "<p class='warn'>⚠ " + esc(w) + "</p>").join("") +
    ws.filter((w) => !(mine.length && pp.includes(w))).map((w) => "<p class='warn'>⚠ " + core(w) + "</p>").join("");
}

function showAnswer(a, req) {
  answer = { a, req }; $("out").classList.remove("stale"); $("stale").hidden = true;
  const sup = (a.inputs && a.inputs.support) || req.support, bad = a.limit === "unstable" || !(a.max_load_kg > 0);
  $("answer").innerHTML = (bad ? "<div class='nolift' role='alert'>" + esc(T("doNotLift")) + "</div>" : "") + "<h2 id='out-h' tabindex='-1'>" + esc(T("permitted")) + "</h2>" +
    "<p class='big' id='big'>" + esc(bad ? T("zeroNoLift") : L(a.max_load_kg)) + "</p><p class='gov' id='gov'>" + esc(limitWords(a, sup)) + "</p>" + matAdvice(a, sup, req) +
    envelopeLine(a) + "<p class='for' id='for'><b>" + esc(T("for")) + "</b> " + esc(echo(a, req)) + "</p>" + warnings(a);
  const open = !!$("evidence").querySelector("details[open]");
  $("evidence").innerHTML = evidence(a, sup);
  if (open) $("evidence").firstChild.open = true;
  $("print").hidden = false; planHeader(a); util(); draw();
}

function util() { // utilisation of the permitted load by the planned load (not part of the calculation)
  const errs = [], plan = parse("planned", errs), a = answer && answer.a;
  if (!a || plan === null || errs.length) { $("util").innerHTML = ""; return; }
  const kg = kgUnit ? plan : plan * 1000, ratio = a.max_load_kg > 0 ? kg / a.max_load_kg : Infinity, pc = Math.min(ratio, 1) * 100;
  const col = ratio > 1 ? "var(--bad)" : ratio > 0.9 ? "#8a5a00" : "#1b6e2d";
  if (!isFinite(ratio)) { $("util").innerHTML = "<p class='lbl' id='util-l'>" + esc(T("utilNone", { kg: L(kg) })) + "</p>"; return; }
  $("util").innerHTML = "<p class='lbl' id='util-l'>" + esc(T("util", { kg: L(kg), pc: fmt(ratio * 100, 0) })) + "</p>" +
    "<div class='bar' role='img' aria-labelledby='util-l'><span style='width:" + pc + "%;background:" + col + "'></span></div>" +
    (ratio > 1 ? "<div class='nolift'>" + esc(T("utilOver")) + "</div>" : "");
}

function plotButton(a) {
  if (a.limit === "unstable" || !a.governing_support) return "";
  return "<button type='button' id='plot-btn' class='tog'>" + esc(T("plotBtn", { s: a.governing_support })) + "</button><div id='plot' aria-live='polite'></div>";
}

async function loadPlot() { // the governing support force at the permitted load, from /v1/simulate/plot
  const a = answer.a, req = answer.req, sid = a.governing_support, gc = a.governing_case;
  const inCase = !!(gc && gc.parameters && Object.keys(gc.parameters).length); // the governing simulation itself
  const body = { ...req, planned_load_kg: undefined, load_kg: a.max_load_kg };
  if (inCase) Object.assign(body, { ground: { ...req.ground, compressibility_mn_per_m3: gc.compressibility_mn_per_m3 }, parameters: gc.parameters });
  $("plot").textContent = T("simulating");
  try {
    const res = await fetch("v1/simulate/plot?format=svg&coordinates=" + sid, {
      method: "POST", headers: headers(), body: JSON.stringify(body) });
    if (!res.ok) { $("plot").textContent = T("noPlotHttp", { s: res.status }); return; }
    const svg = await res.text();
    $("plot").innerHTML = "<div class='scroll' id='plot-box' role='region' tabindex='0' aria-label='" + esc(T("plotLabel", { s: sid })) + "'>" + svg.slice(svg.indexOf("<svg")) +
      "</div><button type='button' id='plot-zoom' class='tog' aria-pressed='false'>" + esc(T("plotZoom")) + "</button><p class='muted'>" + esc(T(inCase ? "plotNoteCase" : "plotNote", { s: sid, kg: L(a.max_load_kg) })) +
      (LANG === "en" ? "" : " " + esc(T("plotCore"))) + "</p>";
    const pic = $("plot").querySelector("svg"), vb = pic.viewBox.baseVal;
    pic.removeAttribute("width"); pic.removeAttribute("height"); // sized by its viewBox: as high as its content at the width it gets
    if (vb && vb.width) pic.style.aspectRatio = vb.width + " / " + vb.height;
    pic.setAttribute("aria-label", T("plotLabel", { s: sid })); pic.setAttribute("role", "img");
    pic.setAttribute("lang", "en"); // its lettering is the core's (matplotlib's), in English
  } catch (e) {
    $("plot").textContent = T("noPlot");
  }
}

function stamp(v) { // job, site, date and crane: the head of a printed plan or chart
  const job = $("job").value.trim(), site = $("site").value.trim();
  return [T("pJob") + ": " + (job || "–"), T("pSite") + ": " + (site || "–"), T("pDate") + ": " + new Date().toISOString().slice(0, 16).replace("T", " "),
    T("pCrane") + ": " + (v.crane_id || "?") + " (" + T("vParams", { v: v.parameter_set_version || "?" }) + ")"];
}

function planHeader(a) {
  const parts = stamp(a.versions || {});
  if (a.advice_id) parts.push(T("pAdvice") + ": " + a.advice_id);
  $("plan-meta").textContent = parts.join(" · ");
}

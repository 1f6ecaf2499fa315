"use strict";
// The load chart: radius x boom length for the form's ground and operation, from POST
// v1/load-chart (up to 4 cells answered at once, more as a job polled at v1/jobs/{id} with its
// progress; DELETE cancels it). Cells in t (rounded down), each with the limit that governs it.
let chart = null, chartJob = null; // chart: { data, req }; chartJob: { id, stop } while one runs
const POLL_MS = 500;
const LIMIT_KEYS = { "lift-off": "cLiftOff", "ground-bearing": "cGround", structure: "cStructure", reach: "cReach", capacity: "cCapacity",
  "hoisting-factor": "cHoist", "validated-range": "cRange", unstable: "cUnstable" };

function steps(errs, from, to, step, max, what) { // from, from + step, ... up to to (inclusive), at most max values
  const a = need(from, parse(from, errs), errs, what), b = need(to, parse(to, errs), errs, what), d = parse(step, errs);
  if (a === null || b === null) return null;
  if (b < a) { errs.push([to, T("errToBelow")]); return null; }
  const n = d && d > 0 ? Math.floor((b - a) / d + 1e-9) + 1 : 1;
  if (!(d > 0) && b > a) { errs.push([step, T("errStep")]); return null; }
  if (n > max) { errs.push([step, T("errTooMany", { n, max })]); return null; }
  const out = [];
  for (let k = 0; k < n; k++) out.push(Math.round((a + k * d) * 1000) / 1000);
  if (out[out.length - 1] < b - 1e-9 && out.length < max) out.push(b); // the end always in the chart
  return out;
}

function chartRequest(errs) {
  const body = situation(errs);
  body.radii_m = steps(errs, "r-from", "r-to", "r-step", 12, "nRadius");
  body.boom_lengths_m = steps(errs, "b-from", "b-to", "b-step", 8, "nBoom");
  return body;
}

function cellHtml(c) {
  if (c.max_load_kg == null) return "<td class='none'><b>–</b><span>" + esc(T("cNoValue")) + "</span></td>"; // why: under the table, in the core's words
  const sup = c.governing_support && ["lift-off", "ground-bearing", "unstable"].includes(c.limit) ? " " + c.governing_support : "";
  return "<td" + (c.limit === "ground-bearing" ? " class='gb'" : "") + " data-kg='" + c.max_load_kg + "' data-limit='" + esc(c.limit) + "'><b>" +
    esc(L(c.max_load_kg)) + "</b><span>" + esc(T(LIMIT_KEYS[c.limit] || "cOther") + sup) + "</span></td>";
}

function showChart() {
  const d = chart.data, w = d.radii_m.length, sup = (d.inputs && d.inputs.support) || chart.req.support;
  const head = "<tr><th scope='col'>" + esc(T("chartCorner")).replace(" / ", "<br>") + "</th>" + d.radii_m.map((r) => "<th scope='col'>" + fmt(r) + " m</th>").join("") + "</tr>";
  const rows = d.boom_lengths_m.map((b, j) => "<tr><th scope='row'>" + fmt(b) + " m</th>" + d.cells.slice(j * w, (j + 1) * w).map(cellHtml).join("") + "</tr>").join("");
  const ground = d.inputs && d.inputs.ground ? groundWords(d.inputs.ground, sup) : "", ops = (d.inputs && d.inputs.operations) || [].concat(chart.req.operation);
  $("chart-table").innerHTML = "<p class='for' id='chart-for'><b>" + esc(T("for")) + "</b> " + esc(T("chartFor", { sup: T("on_" + sup), ground, op: ops.map(opWords).join(" + "),
    from: T(ops.every((o) => !OPS[o.type]) ? "boomAt" : "fromBoomAt"), s: fmt((d.inputs || chart.req).slew_start_deg ?? 0, 1) })) +
    "</p><p class='lbl' id='chart-cap'>" + esc(T("chartCaption", { unit: kgUnit ? "kg" : "t" })) + "</p><div class='scroll' role='region' tabindex='0' aria-labelledby='chart-cap'>" +
    "<table aria-labelledby='chart-cap'><thead>" + head + "</thead><tbody>" + rows + "</tbody></table></div><p class='muted'>" + esc(T("chartNote")) + "</p>" + coreNotes(d);
  $("chart-meta").textContent = stamp(d.versions || {}).concat(d.advice_id ? [T("pAdvice") + ": " + d.advice_id] : []).join(" · ");
  $("chart").classList.add("has-chart"); $("chart").classList.remove("stale"); $("chart-stale").hidden = true; $("chart-print").hidden = false;
}

function coreNotes(d) { // each reason a cell has no value, with its cells (boom / radius): the core's English, not guessed at
  const why = new Map();
  d.cells.filter((c) => c.max_load_kg == null && c.error).forEach((c) => why.set(c.error, (why.get(c.error) || []).concat(fmt(c.boom_length_m) + " m / " + fmt(c.radius_m) + " m")));
  if (!why.size) return "";
  return "<p class='lbl'>" + esc(T("chartCoreNotes")) + "</p><ul id='chart-core'>" + [...why].map(([e, at]) => "<li>" + esc(T("chartCorner").replace(/ [↓→]/g, "") + ": " + at.join(", ")) +
    " — <span lang='en'>" + esc(e) + "</span></li>").join("") + "</ul>";
}

function progress(done, total) {
  $("chart-progress").max = total; $("chart-progress").value = done;
  $("chart-progress-l").textContent = T("chartProgress", { done, total });
}

function chartBusy(on) {
  $("chart-go").disabled = on; $("chart-go").textContent = T(on ? "chartBusy" : "chartGo"); $("chart-cancel").hidden = !on;
  $("chart-progress-box").hidden = !on;
  if (on) $("chart").setAttribute("aria-busy", "true"); else $("chart").removeAttribute("aria-busy");
}

function chartField(d) { // a refused chart request: its own ranges here, the rest at the form's fields
  const own = /radii_m/.test(d.field) ? ["r-from", T("nRadius"), "m"] : /boom_lengths_m/.test(d.field) ? ["b-from", T("nBoom"), "m"] : null;
  const [id, name, unit, scale] = own ? [...own, 1] : fieldFor(d.field);
  return [id, plain(d, name, unit, scale)];
}

function chartFailed(msg) { chartBusy(false); showErrors([], [msg], $("chart-err")); }

async function poll(id, mine) { // until the job ends or is cancelled here
  while (chartJob === mine) {
    const r = await api("jobs/" + id);
    if (chartJob !== mine) return;
    if (!r.ok) { chartJob = null; chartFailed(failureWords(r)); return; }
    progress(r.data.progress.done, r.data.progress.total);
    if (r.data.status === "done" || r.data.status === "done_with_errors") {
      chartJob = null; chart = { data: r.data.result, req: mine.req }; chartBusy(false); showChart(); return;
    }
    if (!["queued", "running"].includes(r.data.status)) {
      const e = r.data.error || {}, why = typeof e.detail === "string" ? " " + core(e.detail) : "";
      chartJob = null; chartFailed({ h: esc(T("jobEnded", { s: T("job_" + r.data.status) })) + why }); return;
    }
    await new Promise((ok) => setTimeout(ok, POLL_MS));
  }
}

async function makeChart() {
  if (chartJob) return;
  clearErrors($("chart")); $("chart-err").hidden = true;
  const errs = [], body = chartRequest(errs);
  if (errs.length) {
    const own = errs.filter(([id]) => $("chart").contains($(id))), form = errs.filter((e) => !own.includes(e));
    if (form.length) showErrors(form, [T("chartFormFirst")]); else showErrors(own, [], $("chart-err"));
    return;
  }
  const mine = { id: null, req: body };
  chartJob = mine; chartBusy(true); progress(0, body.radii_m.length * body.boom_lengths_m.length);
  try {
    const r = await api("load-chart", body);
    if (r.status === 202) { mine.id = r.data.id; await poll(r.data.id, mine); return; }
    chartJob = null;
    if (r.ok) { progress(r.data.cells.length, r.data.cells.length); chart = { data: r.data, req: body }; chartBusy(false); showChart(); return; }
    if (r.data && Array.isArray(r.data.detail) && r.data.detail.length) { chartBusy(false); const list = r.data.detail.map(chartField);
      showErrors(list, [], list.every(([id]) => id && $("chart").contains($(id))) ? $("chart-err") : undefined); return; }
    chartFailed(failureWords(r));
  } catch (e) {
    if (chartJob === mine) chartJob = null;
    chartFailed(T("noService"));
  }
}

async function cancelChart() {
  const job = chartJob;
  if (!job) return;
  chartJob = null; chartBusy(false); showErrors([], [T("chartCancelled")], $("chart-err"));
  if (job.id) { try { await api("jobs/" + job.id, null, undefined, "DELETE"); } catch (e) { /* it ends by itself */ } }
}

function chartStale() { // the form's ground or operation changed: the chart no longer answers it
  if (!chart) return;
  $("chart").classList.add("stale"); $("chart-stale").hidden = false; $("chart-stale").textContent = T("chartStale");
}

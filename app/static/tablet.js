"use strict";
// The page's start and its wiring: language, calculation (Enter or Calculate, cancel), stale
// answers, the unit, the chart's buttons, printing.
let ctrl = null, classes = [];

function applyStrings() { // every static string of the page from the table of its language
  document.documentElement.lang = LANG;
  document.title = T("title");
  document.querySelectorAll("[data-t]").forEach((e) => { e.textContent = T(e.dataset.t); });
  document.querySelectorAll("[data-t-ph]").forEach((e) => { e.placeholder = T(e.dataset.tPh); });
  $("lang").value = LANG; $("lang").setAttribute("aria-label", T("language"));
  if ($("intro")) $("intro").innerHTML = T("intro", { b: "<b>" + esc(T("calculate")) + "</b>" }); // until the first answer
  $("stale").textContent = T("stale"); $("unit").textContent = T("showKg");
  $("planned-l").textContent = T("plannedL", { u: kgUnit ? "kg" : "t" });
  if (classes.length) fillClasses();
  $("mats-none").textContent = T("matsNone", { d: crane ? fmt(crane.p.outrigger_pad_diameter_m) : "?" }); // the pad from the parameter set
  opLabels();
}

function setLanguage(lang, first) {
  LANG = lang; STR = LANGS[lang]; NUM = STR.numberLocale;
  if (!first) localStorage.setItem("crane-lang", lang);
  document.querySelectorAll("input[inputmode=decimal]").forEach((e) => { // typed numbers in the new decimal mark
    if (/^-?\d+([.,]\d+)?$/.test(e.value.trim())) e.value = numIn(e.value.trim().replace(",", "."));
  });
  applyStrings();
  if (answer) showAnswer(answer.a, answer.req); else draw();
  if (chart) showChart();
}

function markStale(calculating) {
  if (aroundCtrl) aroundCtrl.abort();
  if (!answer) return;
  $("out").classList.add("stale"); $("stale").hidden = false;
  $("stale").textContent = T("stale") + (calculating ? " " + T("staleBusy") : ""); draw();
}

async function calc(ev) {
  ev.preventDefault();
  if (ctrl) return;
  clearErrors($("form"));
  const errs = [], body = request(errs);
  if (errs.length) { showErrors(errs); return; }
  if ($("key").value) localStorage.setItem("crane-key", $("key").value);
  ctrl = new AbortController(); markStale(true); around = null;
  $("go").disabled = true; $("go").textContent = T("calculating"); $("cancel").hidden = false; $("out").setAttribute("aria-busy", "true");
  try {
    const r = await api("max-load", body, ctrl.signal);
    if (r.ok) {
      showAnswer(r.data, body); $("out").scrollIntoView({ block: "start" }); $("out-h").focus({ preventScroll: true });
    } else if (r.data && Array.isArray(r.data.detail) && r.data.detail.length) {
      showErrors(r.data.detail.map((d) => { const [id, name, unit, scale] = fieldFor(d.field); return [id, plain(d, name, unit, scale)]; }));
    } else showErrors([], [r.data ? failureWords(r) : T("noAnswer") + " (HTTP " + r.status + ")."]);
  } catch (e) {
    showErrors([], [T(e.name === "AbortError" ? "cancelled" : "noService")]);
  } finally {
    ctrl = null; $("go").disabled = false; $("go").textContent = T("calculate"); $("cancel").hidden = true; $("out").removeAttribute("aria-busy");
    if (answer && $("out").classList.contains("stale")) $("stale").textContent = T("stale");
  }
}

function setUnit(kg) {
  const errs = [], v = parse("planned", errs);
  if (v !== null && kg !== kgUnit) $("planned").value = numIn(kg ? Math.round(v * 1000) : v / 1000);
  kgUnit = kg; localStorage.setItem("crane-unit", kg ? "kg" : "t");
  $("unit").setAttribute("aria-pressed", String(kg)); $("unit").textContent = T("showKg");
  $("planned").dataset.max = kg ? "16000" : "16"; $("planned-l").textContent = T("plannedL", { u: kg ? "kg" : "t" });
  if (answer) showAnswer(answer.a, answer.req);
  if (chart) showChart();
}

const classCp = (g) => { const r = g.compressibility_range_mn_per_m3; return Array.isArray(r) ? fmt(r[0], 2) + "–" + fmt(r[1], 2) : fmt(g.compressibility_mn_per_m3, 1); }; // the range a class stands for, its ends unrounded (11.75, not 11.8)

function fillClasses() {
  const keep = $("gclass").value;
  $("gclass").innerHTML = "<option value=''>" + esc(T("noClassOption")) + "</option>" + classes.map((g) => "<option value='" + esc(g.name) + "'" + (LANG !== "en" && !STR["gc_" + g.name] ? " lang='en'" : "") + ">" + // a name not in the table: the API's English
    esc(gcName(g.name)) + " — " + fmt(g.allowable_kpa, 0) + " kPa, " + classCp(g) + " MN/m³</option>").join("");
  $("gclass").value = keep;
}

function printing(what) { // which part a print button prints; both when the browser's own print is used
  document.body.classList.add(what);
  window.print();
}

async function init() {
  setLanguage(pickLanguage(), true);
  for (const b of $("cmode").children) b.addEventListener("click", () => { setMode(b.dataset.mode); markStale(false); chartStale(); });
  $("lang").addEventListener("change", () => setLanguage($("lang").value));
  $("op").addEventListener("change", setOp); $("form").addEventListener("submit", calc);
  $("cancel").addEventListener("click", () => ctrl && ctrl.abort());
  $("unit").addEventListener("click", () => { const st = $("out").classList.contains("stale"); setUnit(!kgUnit); if (st) markStale(false); });
  const changed = (e) => {
    const id = e.target.id;
    if (id === "planned") { util(); if (answer && answer.a.limit === "ground-bearing") markStale(false); } // it aims the mat advice
    else if (id === "job" || id === "site") { if (answer) planHeader(answer.a); if (chart) showChart(); } // printed only
    else {
      if (id === "op2" || id === "op2-on") opLabels();
      matUi(); markStale(false); draw();
      if (id !== "radius" && id !== "boom") chartStale(); // the chart has its own radii and boom lengths
    }
  };
  $("evidence").addEventListener("click", (e) => {
    if (e.target.id === "plot-btn") loadPlot();
    if (e.target.id === "plot-zoom") { const on = $("plot-box").classList.toggle("zoom"); e.target.setAttribute("aria-pressed", String(on)); } // the core's lettering legible, sideways scroll
  });
  $("print").addEventListener("click", () => printing("print-plan"));
  $("chart-print").addEventListener("click", () => printing("print-chart"));
  window.addEventListener("afterprint", () => document.body.classList.remove("print-plan", "print-chart"));
  $("view").addEventListener("click", (e) => { if (e.target.id === "around-btn" && answer) loadAround(answer.req); });
  $("form").addEventListener("input", changed); $("form").addEventListener("change", changed);
  $("chart-go").addEventListener("click", makeChart); $("chart-cancel").addEventListener("click", cancelChart);
  $("chart-form").addEventListener("keydown", (e) => { if (e.key === "Enter" && e.target.tagName === "INPUT") { e.preventDefault(); makeChart(); } });
  setOp(); setUnit(kgUnit);
  const [gc] = await Promise.all([api("ground-classes").catch(() => null), loadCrane()]); // the geometry is there once the classes are
  classes = gc && gc.ok && Array.isArray(gc.data) ? gc.data : [];
  fillClasses(); applyStrings();
  $("gclass").value = classes.some((g) => g.name === "stiff clay") ? "stiff clay" : classes.length ? classes[0].name : "";
  if (!classes.length) setMode("one");
  draw();
}
init();

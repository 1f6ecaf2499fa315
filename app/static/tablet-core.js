"use strict";
// Shared by the page's scripts: the string table in use, number formatting and parsing in the
// page's language, the API calls (paths relative to the page: it works behind a path prefix).
const $ = (id) => document.getElementById(id);
const LANGS = window.CRANE_STRINGS; // { en: {...}, de: {...} } from strings-*.js
let LANG = "en", STR = LANGS.en, NUM = "en"; // NUM: the Intl locale of numbers

function pickLanguage() { // a choice made on this tablet, else the browser's languages, else English
  const kept = localStorage.getItem("crane-lang");
  if (kept && LANGS[kept]) return kept;
  for (const l of navigator.languages || [navigator.language || "en"]) {
    const base = String(l).toLowerCase().split("-")[0];
    if (LANGS[base]) return base;
  }
  return "en";
}

function T(key, vars) { // the string for key in the page's language, {name} filled from vars
  const s = key in STR ? STR[key] : LANGS.en[key];
  if (s === undefined) return key;
  return vars ? s.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? String(vars[k]) : m)) : s;
}

const esc = (s) => String(s).replace(/[&<>"']/g, (c) => "&#" + c.charCodeAt(0) + ";");
const fmt = (v, d = 2) => new Intl.NumberFormat(NUM, { maximumFractionDigits: d }).format(Number(v));
const fmtFixed = (v, d) => new Intl.NumberFormat(NUM, { minimumFractionDigits: d, maximumFractionDigits: d }).format(v);
const DEC = () => new Intl.NumberFormat(NUM).format(1.5).charAt(1); // the decimal mark: "." or ","
const numIn = (v) => String(v).replace(".", DEC()); // a number as it is typed in this language
let kgUnit = localStorage.getItem("crane-unit") === "kg";
const L = (kg) => kg === null || kg === undefined ? T("none") : kgUnit
  ? new Intl.NumberFormat(NUM).format(Math.floor(kg)) + " kg"
  : fmtFixed(Math.floor(kg / 10) / 100, 2) + " t"; // rounded down, one rule everywhere
const Lup = (kg) => kgUnit // a load that broke a limit: rounded up, never shown as a load that held
  ? new Intl.NumberFormat(NUM).format(Math.ceil(kg)) + " kg"
  : fmtFixed(Math.ceil(kg / 10) / 100, 2) + " t";
const kN = (n) => fmt(n / 1000, 1) + " kN";
const mat = (n, kpa) => fmt(Math.ceil(Math.sqrt(n / (kpa * 1000)) * 10) / 10, 1); // square mat side for a pad force on the allowable pressure, m
const POS = ["front-left", "rear-left", "rear-right", "front-right"]; // the API's support positions S0-S3
const posName = (i) => T("pos" + i);
const pad = (i, sup) => T("padName", { pos: posName(i), w: T(sup === "tyres" ? "wheel" : "padWord"), i });

function parse(id, errs) { // decimal comma or point; ambiguous or malformed text is refused, never guessed
  const el = $(id), t = el.value.trim().replace(/^[\u2212\u2013]/, "-");
  if (t === "") return null;
  let msg = null;
  if (/[.,].*[.,]/.test(t)) msg = T("errOneMark");
  else if (!/^[+-]?(\d+([.,]\d*)?|[.,]\d+)$/.test(t)) msg = T("errNumber");
  else {
    const v = Number(t.replace(",", ".")), whole = Number(t.replace(/[.,]/, ""));
    if (/^[+-]?[1-9]\d{0,2}[.,]\d{3}$/.test(t) && Math.abs(whole) <= Number(el.dataset.max || 0)) {
      msg = T("errAmbiguous", { t, v: fmt(v, 3), whole });
    } else return v;
  }
  errs.push([id, msg]);
  return null;
}

function need(id, v, errs, what) { // what: a string key naming the value
  let w = T(what);
  if (T("lowerNames") === "yes") w = w.charAt(0).toLowerCase() + w.slice(1); // "Enter the radius."
  if (v === null && !errs.some((e) => e[0] === id)) errs.push([id, T("errEnter", { what: w })]);
  return v;
}

function headers() {
  const h = { "Content-Type": "application/json" }, key = $("key").value || localStorage.getItem("crane-key") || "";
  if (key) h["X-API-Key"] = key;
  return h;
}

async function api(path, body, signal, method) { // { ok, status, data, headers }
  const opts = body ? { method: method || "POST", headers: headers(), body: JSON.stringify(body), signal }
    : { method: method || "GET", headers: headers(), signal };
  const res = await fetch("v1/" + path, opts); // relative: works behind a path prefix
  let data = null;
  try { data = await res.json(); } catch (e) { data = null; }
  if (res.status === 401) $("keybox").hidden = false;
  return { ok: res.ok, status: res.status, data, headers: res.headers };
}

// Free text of the API (its warnings, refusal details, case labels) is English and is never
// translated here (a safety message must not be guessed at): it is shown as the calculation core
// wrote it, marked lang="en", and on a page in another language under a label saying so.
const core = (text, named) => LANG === "en" || named ? "<span class='core' lang='en'>" + esc(text) + "</span>" // named: its label already says whose words
  : "<span class='core'><span class='core-l'>" + esc(T("coreWords")) + "</span> <span lang='en'>" + esc(text) + "</span></span>";
const msgHtml = (m) => (typeof m === "string" ? esc(m) : m.h); // a message: plain text, or { h: html }

function failureWords(r) { // a refusal that names no field: its code in the page's words, then the service's own text
  const d = r.data || {}, known = { busy: "failBusy", compute_timeout: "failTimeout", worker_died: "failWorker", unauthorized: "failKey",
    forbidden: "failKey", payload_too_large: "failTooLarge", too_many_requests: "failBusy", internal_error: "failInternal",
    not_found: "failNotFound", cancelled: "failCancelled", interrupted: "failInterrupted" }[d.error];
  const words = T(known || "failOther", { s: r.status || "?" }), detail = typeof d.detail === "string" ? d.detail : "";
  return { h: esc(words) + (detail ? " " + core(detail) : "") };
}

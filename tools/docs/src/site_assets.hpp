// tools/docs/src/site_assets.hpp: the site's stylesheet and its one script (search and copy),
// written by shadebook itself: no third-party code, nothing fetched.
#pragma once

namespace shadebook::docs {

inline constexpr const char* kSiteCss = R"(/* shadebook reference: one stylesheet, no web fonts. */
:root { --ink: #1d1d1f; --muted: #5b5b60; --line: #d8d8dc; --bg: #ffffff; --code-bg: #f5f5f7; --accent: #0b57d0;
        --pass: #e6f4ea; --fail: #fce8e6; --known: #fef7e0; --na: #f1f3f4; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--ink); background: var(--bg); font: 16px/1.5 system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; }
a { color: var(--accent); }
a:focus-visible, button:focus-visible, input:focus-visible, summary:focus-visible { outline: 3px solid #f29900; outline-offset: 2px; }
.skip { position: absolute; left: -9999px; top: 0; background: #fff; padding: .5em 1em; }
.skip:focus { left: 1em; z-index: 10; }
header.top { display: flex; flex-wrap: wrap; gap: 1em; align-items: center; justify-content: space-between; padding: .6em 1.5em;
             border-bottom: 1px solid var(--line); background: #fafafa; }
header.top .home { font-weight: 600; text-decoration: none; color: var(--ink); }
form.search { display: flex; gap: .5em; align-items: center; }
form.search label { color: var(--muted); font-size: .9em; }
form.search input { font: inherit; padding: .3em .6em; width: 20em; max-width: 60vw; border: 1px solid var(--line); border-radius: 4px; }
form.search button, button.copy { font: inherit; padding: .25em .8em; border: 1px solid var(--line); border-radius: 4px; background: #fff; cursor: pointer; }
nav.crumbs { padding: .4em 1.5em; font-size: .9em; color: var(--muted); }
main { max-width: 70em; margin: 0 auto; padding: 1em 1.5em 3em; }
footer { border-top: 1px solid var(--line); color: var(--muted); font-size: .85em; padding: 1em 1.5em; }
h1 { font-size: 1.7em; margin: .4em 0; }
h2 { font-size: 1.35em; margin-top: 2em; border-bottom: 1px solid var(--line); padding-bottom: .2em; }
h3 { font-size: 1.1em; margin-top: 1.5em; }
h4 { font-size: 1em; margin: 1.2em 0 .4em; font-weight: 600; }
.lead { font-size: 1.1em; color: var(--muted); }
.small { font-size: .88em; color: var(--muted); }
code, pre { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: .9em; }
pre { background: var(--code-bg); padding: .8em 1em; overflow-x: auto; border-radius: 4px; line-height: 1.4; }
pre.sig { padding: .4em 1em; margin: .3em 0; }
pre.prose { white-space: pre-wrap; font-family: inherit; font-size: .95em; }
dl.facts, dl.contract { display: grid; grid-template-columns: max-content 1fr; gap: .3em 1.2em; }
dl.facts dt, dl.contract dt { font-weight: 600; color: var(--muted); }
dl.facts dd, dl.contract dd { margin: 0; }
ul.domain { margin: 0; padding-left: 1.2em; columns: 2; }
.fns li { margin: .15em 0; }
section.fn { border-top: 3px solid var(--line); margin-top: 2.5em; }
section.fn > h2 { border: none; margin-top: .6em; }
.summary { font-size: 1.05em; }
.equation { display: flex; align-items: center; gap: 1.5em; margin: .6em 0; overflow-x: auto; overflow-y: hidden; padding: .2em 0; }
.eqno { color: var(--muted); min-width: 4em; }
math { font-size: 1.1em; font-family: math, "STIX Two Math", "Latin Modern Math", serif; }
.correction { border-left: 4px solid #f29900; padding: .1em 1em; background: #fffaf0; margin: .6em 0; }
figure { margin: 1.2em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid var(--line); }
figcaption { font-size: .9em; color: var(--muted); margin-top: .4em; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; margin: .6em 0; font-size: .9em; }
caption { text-align: left; color: var(--muted); padding-bottom: .3em; caption-side: top; }
th, td { border: 1px solid var(--line); padding: .2em .6em; text-align: left; vertical-align: top; }
table.precision td { font-variant-numeric: tabular-nums; white-space: nowrap; }
td.pass { background: var(--pass); } td.fail, td.error { background: var(--fail); } td.known { background: var(--known); }
td.na, td.none { background: var(--na); color: var(--muted); }
.u, .rep { color: var(--muted); font-size: .9em; }
ol.notes { font-size: .85em; color: var(--muted); }
.unmeasured { color: var(--muted); font-style: italic; }
details { margin: .5em 0; }
summary { cursor: pointer; }
.copy { display: flex; gap: 1em; align-items: center; margin: .4em 0; }
.copied { color: var(--muted); font-size: .9em; }
.c { color: #5f6368; font-style: italic; } .k { color: #a626a4; } .t { color: #0b57d0; } .b { color: #b35c00; }
.n { color: #098658; } .s { color: #a31515; } .p { color: #6f42c1; } .m { color: #795e26; }
a.f { color: #0b57d0; text-decoration: underline dotted; }
[hidden] { display: none !important; }
)";

inline constexpr const char* kSiteJs = R"(// shadebook reference: the search box and the copy buttons. Works from file:// (no requests).
(function () {
  'use strict';

  function words(text) {
    return text.toLowerCase().split(/\s+/).filter(function (w) { return w.length > 0; });
  }

  // Shows the functions whose name or summary contains every word typed.
  function filter(input) {
    var list = document.getElementById('functions');
    if (!list) { return; }
    var query = words(input.value);
    var items = list.querySelectorAll('li[data-search]');
    var shown = 0;
    items.forEach(function (li) {
      var text = li.getAttribute('data-search');
      var match = query.every(function (w) { return text.indexOf(w) >= 0; });
      li.hidden = !match;
      if (match) { shown += 1; }
    });
    list.querySelectorAll('.family').forEach(function (f) {
      f.hidden = query.length > 0 && f.querySelectorAll('li[data-search]:not([hidden])').length === 0;
    });
    list.querySelectorAll('section.area').forEach(function (a) {
      a.hidden = query.length > 0 && a.querySelectorAll('li[data-search]:not([hidden])').length === 0;
    });
    var status = document.getElementById('search-status');
    if (status) {
      status.textContent = query.length === 0 ? ''
        : shown + ' of ' + items.length + ' functions match \u201c' + input.value.trim() + '\u201d.';
    }
    var none = document.getElementById('no-match');
    if (none) { none.hidden = shown > 0; }
  }

  function copy(button) {
    var pre = document.getElementById(button.getAttribute('data-copy'));
    if (!pre) { return; }
    // The status beside the button is made on the first copy (an empty element would be in the page).
    var status = button.parentNode.querySelector('.copied');
    if (!status) {
      status = document.createElement('span');
      status.className = 'copied';
      status.setAttribute('role', 'status');
      button.parentNode.appendChild(status);
    }
    var text = pre.textContent;
    function done(ok) {
      if (status) { status.textContent = ok ? 'Copied ' + text.length + ' characters.' : 'Copying failed: select the text instead.'; }
      button.setAttribute('data-copied', ok ? 'yes' : 'no');
    }
    function fallback() {
      var area = document.createElement('textarea');
      area.value = text;
      area.setAttribute('readonly', '');
      area.style.position = 'fixed';
      area.style.left = '-9999px';
      document.body.appendChild(area);
      area.select();
      var ok = false;
      try { ok = document.execCommand('copy'); } catch (e) { ok = false; }
      document.body.removeChild(area);
      button.focus();
      done(ok);
    }
    if (navigator.clipboard && navigator.clipboard.writeText) {
      navigator.clipboard.writeText(text).then(function () { done(true); }, fallback);
    } else {
      fallback();
    }
  }

  document.addEventListener('DOMContentLoaded', function () {
    var input = document.getElementById('q');
    var onIndex = document.getElementById('functions') !== null;
    if (input && onIndex) {
      var q = new URLSearchParams(window.location.search).get('q');
      if (q) { input.value = q; }
      filter(input);
      input.addEventListener('input', function () { filter(input); });
      input.form.addEventListener('submit', function (e) {
        e.preventDefault();
        var first = document.querySelector('#functions li[data-search]:not([hidden]) a');
        if (first) { first.focus(); }
      });
    }
    document.querySelectorAll('button.copy').forEach(function (b) {
      b.addEventListener('click', function () { copy(b); });
    });
    document.addEventListener('keydown', function (e) {
      var t = e.target;
      var typing = t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA');
      if (e.key === '/' && input && !typing) { e.preventDefault(); input.focus(); input.select(); }
    });
  });
}());
)";

}  // namespace shadebook::docs

"""The inline style sheet and scripts of the ``dsm report`` page (the verdict filter and the
self-check the browser test reads)."""

#: print-safe badge colours (with a distinct border style per verdict for grey print)
_CSS = """
:root { --fg:#111; --muted:#555; --line:#ccc; }
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: var(--fg);
       max-width: 72rem; margin: 1.5rem auto; padding: 0 1rem; line-height: 1.45; }
h1 { font-size: 1.5rem; } h2 { font-size: 1.25rem; border-bottom: 1px solid var(--line); padding-bottom: .2rem; }
h3 { font-size: 1.05rem; margin-bottom: .3rem; }
table { border-collapse: collapse; width: 100%; font-size: .9rem; }
table.cx { width: auto; }
.wide { overflow-x: auto; max-width: 100%; }
.wide table { width: auto; min-width: 100%; }
th, td { border: 1px solid var(--line); padding: .25rem .45rem; text-align: left; vertical-align: top; }
td.num { white-space: nowrap; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.badge { color: #111; display: inline-block; padding: 0 .4rem; border-radius: .25rem; font-size: .8rem;
         font-weight: 600; letter-spacing: .02em; white-space: nowrap; }
.v-VERIFIED { background: #e6f2e6; border: 1px solid #2b6a2b; }
.v-REFUTED { background: #f7e0e0; border: 2px solid #8a1c1c; }
.v-ERRATUM { background: #fbefd9; border: 2px dashed #8a5a00; }
.v-UNDECIDED { background: #ececec; border: 2px dotted #444; }
.v-NOT-CHECKABLE { background: #fff; border: 1px solid #888; }
.mismatch { outline: 2px solid #8a1c1c; }
.sides { display: grid; grid-template-columns: 1fr 1fr; gap: .8rem; }
.side { border: 1px solid var(--line); padding: .4rem .6rem; overflow-x: auto; }
.side h4 { margin: 0 0 .3rem 0; font-size: .8rem; color: var(--muted); text-transform: uppercase; }
.claim { border-top: 1px solid var(--line); padding: .6rem 0 .8rem 0; }
.meta { color: var(--muted); font-size: .85rem; }
pre { background: #f7f7f7; padding: .4rem; overflow-x: auto; font-size: .8rem; }
code { font-size: .85rem; }
details summary { cursor: pointer; color: var(--muted); }
figure { margin: 1rem 0; } figure img { max-width: 100%; height: auto; border: 1px solid var(--line); }
figcaption { font-size: .85rem; color: var(--muted); }
.filters label { margin-right: .8rem; white-space: nowrap; }
.hidden { display: none; }
math[display="block"] { overflow-x: auto; overflow-y: hidden; }
@media print { .filters { display: none; } }
"""

_FILTER_JS = """
(function () {
  function apply() {
    var boxes = document.querySelectorAll('.filters input[data-verdict]');
    var on = {};
    boxes.forEach(function (b) { on[b.getAttribute('data-verdict')] = b.checked; });
    var mm = document.getElementById('only-mismatch');
    var onlyMismatch = mm && mm.checked;
    var shown = 0;
    document.querySelectorAll('[data-claim-verdict]').forEach(function (el) {
      var v = el.getAttribute('data-claim-verdict');
      var ok = on[v] !== false && (!onlyMismatch || el.getAttribute('data-mismatch') === '1');
      el.classList.toggle('hidden', !ok);
      if (ok && el.tagName === 'TR') { shown += 1; }
    });
    var c = document.getElementById('shown-count');
    if (c) { c.textContent = String(shown); }
  }
  document.querySelectorAll('.filters input').forEach(function (b) { b.addEventListener('change', apply); });
  apply();
})();
"""

_SELFCHECK_JS = """
(function () {
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message || e)); });
  function check() {
    var maths = Array.prototype.slice.call(document.getElementsByTagName('math'));
    var sized = maths.filter(function (m) {
      var r = m.getBoundingClientRect(); return r.width > 0 && r.height > 0; }).length;
    var mrow = document.getElementsByTagName('mrow').length + document.getElementsByTagName('mi').length;
    var isMathML = maths.length > 0 && maths[0].namespaceURI === 'http://www.w3.org/1998/Math/MathML';
    var imgs = Array.prototype.slice.call(document.images);
    var decoded = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
    var out = { math: maths.length, math_sized: sized, math_nodes: mrow, mathml_namespace: isMathML,
                images: imgs.length, images_decoded: decoded, errors: errors };
    var el = document.getElementById('dsm-selfcheck');
    el.setAttribute('data-status', JSON.stringify(out));
    el.textContent = 'Self-check: ' + maths.length + ' formulas (' + sized + ' rendered), ' +
        decoded + '/' + imgs.length + ' figures decoded' + (errors.length ? ', script errors: ' + errors.join('; ') : '') + '.';
  }
  if (document.readyState === 'complete') { check(); } else { window.addEventListener('load', check); }
})();
"""

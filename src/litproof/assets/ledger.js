// The claims ledger: filter by chapter and verdict, sort by seconds. No dependencies.
// Without this script every row shows, in the report's order.
// A graph too wide for its frame opens scrolled to its first box, not to blank margin.
// Before printing, every proof drawer opens (and closes again afterwards).
// A chain whose lines do not fit beside their reasons puts each reason under its line.
// A formula, table or graph wider than its box scrolls: it is then made reachable by the keyboard
// (tabindex 0) and marked (data-lp-scrolls, which draws a shadow at the edge that hides more).
(function () {
  "use strict";

  function ledger(form) {
    var table = document.querySelector("table.lp-ledger");
    if (!table) return;
    var body = table.tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    var shown = form.querySelector(".lp-ledger-shown");
    var sort = form.querySelector(".lp-ledger-sort");
    var order = 0; // 0: the report's order, 1: slowest first, -1: fastest first (each click moves on)

    function apply() {
      var chapter = form.elements.chapter.value;
      var category = form.elements.category.value;
      var count = 0;
      rows.forEach(function (row) {
        var ok = (!chapter || row.dataset.chapter === chapter) && (!category || row.dataset.category === category);
        row.hidden = !ok;
        if (ok) count += 1;
      });
      shown.textContent = shown.dataset.template.replace("{shown}", count).replace("{total}", rows.length);
    }

    function reorder() {
      var sorted = rows.slice();
      if (order !== 0) {
        sorted.sort(function (a, b) { return order * (parseFloat(b.dataset.seconds) - parseFloat(a.dataset.seconds)); });
      }
      sorted.forEach(function (row) { body.appendChild(row); });
      sort.setAttribute("aria-pressed", order === 0 ? "false" : "true");
      sort.dataset.order = order === 0 ? "" : order > 0 ? "slowest" : "fastest";
    }

    form.hidden = false;
    form.addEventListener("change", apply);
    form.addEventListener("submit", function (e) { e.preventDefault(); });
    sort.addEventListener("click", function () {
      order = order === 0 ? 1 : order === 1 ? -1 : 0;
      reorder();
    });
    apply();
  }

  function frame(box) {
    var first = box.querySelector("g.node");
    if (!first || box.scrollWidth <= box.clientWidth) return;
    var r = first.getBoundingClientRect(), b = box.getBoundingClientRect();
    box.scrollLeft += r.left - b.left - 16;
    box.scrollTop += r.top - b.top - 16;
  }

  var BOXES = 'mjx-container[display="true"], div.lp-math, .lp-chain, .lp-lhs, .lp-rhs, .lp-table-wrap, ' +
    ".lp-table-statement, .lp-graph, .md-typeset__scrollwrap, table.lp-vocabulary, table.lp-timing";

  function scrolls(box) {
    var x = getComputedStyle(box).overflowX;
    return (x === "auto" || x === "scroll") && box.scrollWidth > box.clientWidth + 1;
  }

  // A chain whose lines do not fit beside their reasons puts each reason under its line, as the renderer
  // does when the TeX alone shows that they cannot fit (lp-notes-under): measured with the reasons beside.
  function chains() {
    Array.prototype.forEach.call(document.querySelectorAll(".lp-chain"), function (chain) {
      if (chain.classList.contains("lp-notes-under") && !chain.hasAttribute("data-lp-under")) return;
      chain.classList.remove("lp-notes-under");
      chain.removeAttribute("data-lp-under");
      var cut = [chain].concat(Array.prototype.slice.call(chain.querySelectorAll("div.lp-math")));
      if (cut.some(function (box) { return box.scrollWidth > box.clientWidth + 1; })) {
        chain.classList.add("lp-notes-under");
        chain.setAttribute("data-lp-under", "");
      }
    });
  }

  function reachable() {
    chains();
    Array.prototype.forEach.call(document.querySelectorAll(BOXES), function (box) {
      if (scrolls(box)) {
        box.setAttribute("data-lp-scrolls", "");
        if (!box.hasAttribute("tabindex")) {
          box.setAttribute("tabindex", "0");
          box.setAttribute("data-lp-tabindex", "");
        }
      } else {
        box.removeAttribute("data-lp-scrolls");
        if (box.hasAttribute("data-lp-tabindex")) {
          box.removeAttribute("tabindex");
          box.removeAttribute("data-lp-tabindex");
        }
      }
    });
    // the width the marks were last set for: a test waits for it after resizing the page
    document.documentElement.setAttribute("data-lp-reachable", String(window.innerWidth));
  }

  function start() {
    var form = document.querySelector("form.lp-ledger-filter");
    if (form) ledger(form);
    Array.prototype.forEach.call(document.querySelectorAll(".lp-graph"), frame);
    reachable();
    document.addEventListener("toggle", reachable, true); // a drawer that opens may hold a wide formula
    var pending = 0;
    window.addEventListener("resize", function () {
      cancelAnimationFrame(pending);
      pending = requestAnimationFrame(reachable); // once a frame, however many resize events it had
    });
  }

  var opened = [];
  window.addEventListener("beforeprint", function () {
    opened = Array.prototype.filter.call(document.querySelectorAll("details:not([open])"), function (d) {
      d.open = true;
      return true;
    });
  });
  window.addEventListener("afterprint", function () {
    opened.forEach(function (d) { d.open = false; });
    opened = [];
  });

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();

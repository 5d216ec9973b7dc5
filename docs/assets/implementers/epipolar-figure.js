// The interactive epipolar figure of the implementers' page. Plain JavaScript, no dependencies.
// Drag (or move with the arrow keys) a point in one image; its epipolar line is drawn in the other.
// The numbers are the test vector in figure-data.js, generated from the checked model.
(function () {
  "use strict";
  var SVG = "http://www.w3.org/2000/svg";

  function el(name, attrs, parent) {
    var node = document.createElementNS(SVG, name);
    for (var key in attrs) node.setAttribute(key, String(attrs[key]));
    if (parent) parent.appendChild(node);
    return node;
  }

  // l = G (x, y, 1), scaled so that a^2 + b^2 = 1, as reference.epipolar.epipolar_lines; null at the epipole.
  function line(G, x, y) {
    var a = G[0][0] * x + G[0][1] * y + G[0][2];
    var b = G[1][0] * x + G[1][1] * y + G[1][2];
    var c = G[2][0] * x + G[2][1] * y + G[2][2];
    var normSq = a * a + b * b;
    var sizeF = 0;
    for (var i = 0; i < 3; i++) for (var j = 0; j < 3; j++) sizeF += G[i][j] * G[i][j];
    if (normSq <= 1e-26 * sizeF * (x * x + y * y + 1)) return null;
    var n = Math.sqrt(normSq);
    return [a / n, b / n, c / n];
  }

  // The segment of the line inside the image rectangle [-1/2, w - 1/2] x [-1/2, h - 1/2], or null.
  function clip(l, w, h) {
    var x0 = -0.5, x1 = w - 0.5, y0 = -0.5, y1 = h - 0.5, pts = [];
    if (Math.abs(l[1]) > 1e-300) {
      [x0, x1].forEach(function (x) {
        var y = -(l[0] * x + l[2]) / l[1];
        if (y >= y0 && y <= y1) pts.push([x, y]);
      });
    }
    if (Math.abs(l[0]) > 1e-300) {
      [y0, y1].forEach(function (y) {
        var x = -(l[1] * y + l[2]) / l[0];
        if (x >= x0 && x <= x1) pts.push([x, y]);
      });
    }
    if (pts.length < 2) return null;
    pts.sort(function (p, q) { return p[0] - q[0] || p[1] - q[1]; });
    return [pts[0], pts[pts.length - 1]];
  }

  function transpose(F) {
    return [0, 1, 2].map(function (i) { return [0, 1, 2].map(function (j) { return F[j][i]; }); });
  }

  // The readout rounds to what a reader can use: a position and a line's offset to a tenth of a
  // pixel, the unit normal (a, b) to four places (a tenth of a pixel across the image). Negative
  // numbers take the minus sign, and a value that rounds to zero is 0, never -0. The line's own
  // attributes keep every digit, for the browser test against the Python reference.
  function fixed(v, places) {
    var text = v.toFixed(places);
    if (Number(text) === 0) text = (0).toFixed(places);
    return text.replace(/^-/, "\u2212");
  }
  function px(v) { return fixed(v, 1); }
  function unit(v) { return fixed(v, 4); }

  function build(root, data) {
    var F = data.F, Ft = transpose(F);
    var images = [], state = [data.x1[0].slice(), data.x2[0].slice()];
    var labels = root.dataset;
    var wrap = document.createElement("div");
    wrap.className = "lp-epi-images";
    root.appendChild(wrap);
    var live = document.createElement("p");
    live.className = "lp-epi-readout";
    live.setAttribute("aria-live", "polite");
    root.appendChild(live);

    for (var n = 0; n < 2; n++) {
      var size = data.sizes[n], w = size[0], h = size[1];
      var figure = document.createElement("figure");
      figure.className = "lp-epi-image";
      var svg = el("svg", { viewBox: [-0.5, -0.5, w, h].join(" "), role: "group", "aria-label": labels["image" + (n + 1)], "data-image": n + 1 });
      figure.appendChild(svg);
      var caption = document.createElement("figcaption");
      caption.textContent = labels["image" + (n + 1)];
      figure.appendChild(caption);
      wrap.appendChild(figure);
      el("rect", { x: -0.5, y: -0.5, width: w, height: h, class: "lp-epi-frame" }, svg);
      (n === 0 ? data.x1 : data.x2).forEach(function (p) { el("circle", { cx: p[0], cy: p[1], r: 5, class: "lp-epi-sample" }, svg); });
      var e = n === 0 ? data.e1 : data.e2;
      if (e[2] !== 0) {
        var ex = e[0] / e[2], ey = e[1] / e[2];
        if (ex >= 0 && ex <= w && ey >= 0 && ey <= h) el("circle", { cx: ex, cy: ey, r: 7, class: "lp-epi-epipole" }, svg);
      }
      var seg = el("line", { class: "lp-epi-line", "data-which": n === 0 ? 2 : 1 }, svg);
      var dot = el("circle", { r: 12, class: "lp-epi-point", tabindex: 0, role: "slider", "aria-label": labels["point" + (n + 1)], "data-image": n + 1 }, svg);
      images.push({ svg: svg, line: seg, dot: dot, w: w, h: h });
    }

    function draw() {
      var words = [];
      for (var n = 0; n < 2; n++) {
        var me = images[n], other = images[1 - n], p = state[n];
        me.dot.setAttribute("cx", String(p[0]));
        me.dot.setAttribute("cy", String(p[1]));
        me.dot.setAttribute("aria-valuetext", "(" + px(p[0]) + ", " + px(p[1]) + ")");
        var l = line(n === 0 ? F : Ft, p[0], p[1]);  // points of image 1 give lines F x1 in image 2
        var s = l && clip(l, other.w, other.h);
        if (l) {
          other.line.setAttribute("data-a", String(l[0]));
          other.line.setAttribute("data-b", String(l[1]));
          other.line.setAttribute("data-c", String(l[2]));
        } else {
          ["data-a", "data-b", "data-c"].forEach(function (k) { other.line.removeAttribute(k); });
        }
        if (s) {
          other.line.setAttribute("x1", String(s[0][0]));
          other.line.setAttribute("y1", String(s[0][1]));
          other.line.setAttribute("x2", String(s[1][0]));
          other.line.setAttribute("y2", String(s[1][1]));
          other.line.removeAttribute("visibility");
        } else {
          other.line.setAttribute("visibility", "hidden");
        }
        var text = labels["readout" + (n + 1)].replace("{x}", px(p[0])).replace("{y}", px(p[1]));
        words.push(l ? text.replace("{a}", unit(l[0])).replace("{b}", unit(l[1])).replace("{c}", px(l[2])) : labels.atEpipole);
      }
      live.textContent = words.join("\n");
    }

    images.forEach(function (image, n) {
      function move(evt) {
        var m = image.svg.getScreenCTM();
        if (!m) return;
        var pt = image.svg.createSVGPoint();
        pt.x = evt.clientX;
        pt.y = evt.clientY;
        var q = pt.matrixTransform(m.inverse());
        state[n] = [Math.min(Math.max(q.x, -0.5), image.w - 0.5), Math.min(Math.max(q.y, -0.5), image.h - 0.5)];
        draw();
      }
      var dragging = false;
      image.svg.addEventListener("pointerdown", function (evt) {
        dragging = true;
        image.svg.setPointerCapture(evt.pointerId);
        move(evt);
        evt.preventDefault();
      });
      image.svg.addEventListener("pointermove", function (evt) { if (dragging) move(evt); });
      image.svg.addEventListener("pointerup", function () { dragging = false; });
      image.svg.addEventListener("pointercancel", function () { dragging = false; });
      image.dot.addEventListener("keydown", function (evt) {
        var step = evt.shiftKey ? 10 : 1, d = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[evt.key];
        if (!d) return;
        state[n] = [Math.min(Math.max(state[n][0] + d[0], -0.5), image.w - 0.5), Math.min(Math.max(state[n][1] + d[1], -0.5), image.h - 0.5)];
        draw();
        evt.preventDefault();
      });
    });
    draw();
    root.classList.add("lp-epi-ready");
  }

  function start() {
    var data = window.litproofEpipolarData;
    document.querySelectorAll(".lp-epipolar").forEach(function (root) { if (data) build(root, data); });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();

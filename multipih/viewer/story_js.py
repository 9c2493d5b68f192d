"""The story panel's browser code: plots with stage bands, event marks and a time cursor.

viser 1.1.1 has no public hook for page scripts; its ``RunJavascriptMessage`` (what it uses to
load plotly.js) runs a source string once per client and is kept in scene recordings, so the
same code runs in ``multipih view`` and in the ``--export-html`` page. It is sent once per
server (:func:`multipih.viewer.server.run_javascript`); the data comes per episode:

- ``live`` mode (``multipih view``): the data is a JSON ``<script type="application/json"
  class="multipih-story-data">`` inside a GUI HTML element (scripts in viser's HTML elements are
  not run, their text is kept); the frame shown is the ``data-k`` / ``data-t`` of the readout
  (``.multipih-readout``); a click on a plot types the frame into the frame slider's number box
  (``SLIDER_ID`` is the slider's element id), as a person would.
- ``export`` mode: ``window.multipihStory.install({...})`` with the data, the readout of each
  recorded frame and the recording's frame period; a floating panel follows viser's play bar
  (its ``role=slider`` element's ``aria-valuenow``) and a click seeks it through its time box.

An episode with the contact-state monitor's track (``payload.monitor``) gets one more strip
under the stage strip, on the plots' time axis: the monitor's state as a colour per run (the
"no reading" stretch hatched), that state's posterior as a line below it, and a legend
(``.ms-monitor`` with ``data-segments``).

``window.multipihStory.state`` (frame, time, plots drawn, monitor runs drawn, seeks
sent) is for tests.
"""

from __future__ import annotations

SOURCE = r"""
(function () {
  "use strict";
  var S = window.multipihStory;
  if (!S) {
    S = window.multipihStory = {
      state: { k: -1, t: NaN, plots: 0, monitor: 0, seeks: 0, mode: "", payload: "" },
      cfg: null,
      timer: null,
    };
  }
  // the monitor's "no reading" stretch: grey with diagonal hatching (legend and strip)
  var HATCH = "repeating-linear-gradient(45deg,#9a9a9a 0 1px,#e6e6e6 1px 3px)";
  var CSS = [
    ".multipih-story{font:11px/1.3 sans-serif;color:#333;user-select:none}",
    ".multipih-story .ms-plot{position:relative;margin:2px 0 6px 0;cursor:crosshair}",
    ".multipih-story canvas{display:block;width:100%}",
    ".multipih-story .ms-cursor{position:absolute;top:0;width:2px;margin-left:-1px;",
    "background:#111;opacity:.8;pointer-events:none}",
    ".multipih-story .ms-tip{position:absolute;z-index:5;pointer-events:none;background:#fffe;",
    "border:1px solid #999;border-radius:3px;padding:2px 4px;white-space:nowrap;display:none}",
    ".multipih-story .ms-events{margin:2px 0 6px 0;padding:0;list-style:none}",
    ".multipih-story .ms-events li{cursor:pointer;padding:1px 2px;border-radius:2px}",
    ".multipih-story .ms-events li:hover{background:#e8eef8}",
    ".multipih-story .ms-events li.ms-passed{color:#777}",
    ".multipih-story .ms-legend span{margin-right:8px;white-space:nowrap}",
    ".multipih-story .ms-legend i{display:inline-block;width:10px;height:8px;margin-right:3px}",
    ".multipih-story .ms-legend i.ms-none{background:" + HATCH + "}",
    "#multipih-story-panel{position:fixed;z-index:4;top:8px;right:8px;width:390px;",
    "max-height:calc(100vh - 70px);overflow-y:auto;background:#fffffff2;border:1px solid #bbb;",
    "border-radius:6px;padding:6px 8px;box-shadow:0 1px 6px #0003}",
    "#multipih-story-panel .ms-readout{font:12px/1.35 sans-serif;margin-bottom:4px}",
  ].join("");

  function addCss() {
    if (document.getElementById("multipih-story-css")) return;
    var st = document.createElement("style");
    st.id = "multipih-story-css";
    st.textContent = CSS;
    document.head.appendChild(st);
  }

  function niceTicks(lo, hi, n) {
    var span = hi - lo;
    if (!(span > 0)) return [lo];
    var step = Math.pow(10, Math.floor(Math.log10(span / n)));
    var err = (n * step) / span;
    if (err <= 0.15) step *= 10;
    else if (err <= 0.35) step *= 5;
    else if (err <= 0.75) step *= 2;
    var out = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) {
      out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    }
    return out;
  }
  function fmt(v) {
    var a = Math.abs(v);
    if (a >= 100) return v.toFixed(0);
    if (a >= 10) return v.toFixed(1).replace(/\.0$/, "");
    if (a >= 1) return v.toFixed(2).replace(/\.?0+$/, "");
    return v.toPrecision(2).replace(/\.?0+$/, "");
  }

  // x of time t in a plot box
  function X(box, t) {
    return box.l + ((t - box.t0) / (box.t1 - box.t0)) * (box.w - box.l - box.r);
  }
  function T(box, x) {
    var f = (x - box.l) / (box.w - box.l - box.r);
    return box.t0 + Math.min(1, Math.max(0, f)) * (box.t1 - box.t0);
  }

  function canvas2d(cv, box) {
    // the canvas at the device's pixel ratio, drawn in CSS pixels
    var dpr = window.devicePixelRatio || 1;
    cv.width = Math.round(box.w * dpr);
    cv.height = Math.round(box.h * dpr);
    cv.style.height = box.h + "px";
    var g = cv.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    return g;
  }

  function stageBands(g, P, box, top, bot) {
    P.stages.forEach(function (s) {
      g.fillStyle = s.color;
      g.globalAlpha = 0.13;
      var xa = X(box, s.t0), xb = X(box, s.t1);
      g.fillRect(xa, top, Math.max(xb - xa, 1), bot - top);
      g.globalAlpha = 1;
    });
  }

  function polyline(g, P, ys, box, Y) {
    // one line through the frames, broken where a value is missing
    g.beginPath();
    var pen = false;
    for (var i = 0; i < P.t.length; i++) {
      var v = ys[i];
      if (v === null || !isFinite(v)) { pen = false; continue; }
      var x = X(box, P.t[i]), y = Y(v);
      if (pen) g.lineTo(x, y); else { g.moveTo(x, y); pen = true; }
    }
    g.stroke();
  }

  function eventLines(g, P, box, top, bot) {
    P.events.forEach(function (ev) {
      var x = Math.round(X(box, ev.t)) + 0.5;
      g.setLineDash([2, 3]);
      g.beginPath(); g.moveTo(x, top); g.lineTo(x, bot); g.stroke();
      g.setLineDash([]);
    });
  }

  function drawPlot(cv, plot, P, box) {
    var g = canvas2d(cv, box);
    g.clearRect(0, 0, box.w, box.h);
    var y0 = plot.range[0], y1 = plot.range[1];
    var top = box.t, bot = box.h - box.b;
    function Y(v) { return bot - ((v - y0) / (y1 - y0)) * (bot - top); }
    stageBands(g, P, box, top, bot);
    // grid and ticks
    g.strokeStyle = "#e3e3e3";
    g.fillStyle = "#555";
    g.lineWidth = 1;
    g.font = "10px sans-serif";
    g.textAlign = "right";
    g.textBaseline = "middle";
    niceTicks(y0, y1, 4).forEach(function (v) {
      var y = Math.round(Y(v)) + 0.5;
      g.beginPath(); g.moveTo(box.l, y); g.lineTo(box.w - box.r, y); g.stroke();
      g.fillText(fmt(v), box.l - 3, y);
    });
    g.textAlign = "center";
    g.textBaseline = "top";
    niceTicks(box.t0, box.t1, 6).forEach(function (v) {
      var x = Math.round(X(box, v)) + 0.5;
      g.beginPath(); g.moveTo(x, top); g.lineTo(x, bot); g.stroke();
      g.fillText(fmt(v), x, bot + 2);
    });
    g.strokeStyle = "#999";
    g.strokeRect(box.l + 0.5, top + 0.5, box.w - box.l - box.r - 1, bot - top - 1);
    // series
    g.save();
    g.beginPath(); g.rect(box.l, top, box.w - box.l - box.r, bot - top); g.clip();
    plot.series.forEach(function (se) {
      g.strokeStyle = se.color;
      g.lineWidth = 1.4;
      polyline(g, P, se.y, box, Y);
    });
    g.restore();
    // event marks
    g.strokeStyle = "#333";
    g.fillStyle = "#333";
    eventLines(g, P, box, top, bot);
    P.events.forEach(function (ev) {
      var x = Math.round(X(box, ev.t)) + 0.5;
      g.beginPath(); g.moveTo(x - 3, top); g.lineTo(x + 3, top); g.lineTo(x, top + 5);
      g.closePath(); g.fill();
    });
    // title
    g.fillStyle = "#222";
    g.font = "bold 11px sans-serif";
    g.textAlign = "left";
    g.textBaseline = "top";
    g.fillText(plot.title, box.l, 1);
  }

  function el(tag, cls, parent) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (parent) parent.appendChild(e);
    return e;
  }

  function legend(plot, parent) {
    var lg = el("div", "ms-legend", parent);
    plot.series.forEach(function (se) {
      var sp = el("span", "", lg);
      var i = el("i", "", sp);
      i.style.background = se.color;
      sp.appendChild(document.createTextNode(se.name));
    });
  }

  // render the panel for payload P into container c; seek(t) moves the timeline
  function render(c, P, seek) {
    addCss();
    c.innerHTML = "";
    c.classList.add("multipih-story");
    c.dataset.rendered = P.id;
    var w = Math.max(c.clientWidth || 0, 200);
    var views = [];
    var strip = { title: "Stages", series: [], range: [0, 1], strip: true };
    var M = P.monitor || null;
    var track = M ? { title: M.title, series: [], range: [0, 1], monitor: true } : null;
    var all = [strip].concat(track ? [track] : [], P.plots);
    all.forEach(function (plot, pi) {
      var wrap = el("div", "ms-plot", c);
      wrap.dataset.plot = String(pi);
      var cv = el("canvas", "", wrap);
      // the monitor's track: the time axis of the plots (l, r), a state lane, a posterior lane
      var box = plot.strip ? { w: w, h: 34, l: 6, r: 8, t: 14, b: 4 }
        : plot.monitor ? { w: w, h: 68, l: 42, r: 8, t: 16, b: 4 }
        : { w: w, h: Math.round(w / 2.3), l: 42, r: 8, t: 16, b: 14 };
      box.t0 = P.t0;
      box.t1 = P.t1;
      if (plot.strip) drawStrip(cv, P, box);
      else if (plot.monitor) drawMonitor(cv, P, box);
      else drawPlot(cv, plot, P, box);
      var cur = el("div", "ms-cursor", wrap);
      cur.style.top = box.t + "px";
      cur.style.height = box.h - box.t - box.b + "px";
      cur.style.display = "none";
      var tip = el("div", "ms-tip", wrap);
      if (plot.monitor) {
        wrap.classList.add("ms-monitor");
        wrap.dataset.segments = String(M.segments.length);
        monitorLegend(M, wrap);
      } else if (!plot.strip) legend(plot, wrap);
      views.push({ box: box, cur: cur, cv: cv });
      cv.addEventListener("click", function (e) {
        var r = cv.getBoundingClientRect();
        seek(T(box, e.clientX - r.left));
      });
      cv.addEventListener("mousemove", function (e) {
        var r = cv.getBoundingClientRect();
        var x = e.clientX - r.left;
        var t = T(box, x);
        var txt = "t = " + t.toFixed(2) + " s";
        var i = nearest(P.t, t);
        if (plot.monitor) txt += " · " + monitorText(M, i);
        else if (!plot.strip) {
          plot.series.forEach(function (se) {
            var v = se.y[i];
            if (v !== null && isFinite(v)) txt += " · " + se.name + " " + fmt(v);
          });
        }
        var st = stageAt(P, t);
        if (st) txt += " · " + st.label;
        P.events.forEach(function (ev) {
          if (Math.abs(X(box, ev.t) - x) <= 4) txt += " · ▼ " + ev.name;
        });
        tip.textContent = txt;
        tip.style.display = "block";
        tip.style.left = Math.min(Math.max(x - 60, 0), box.w - 160) + "px";
        tip.style.top = box.h - 2 + "px";
      });
      cv.addEventListener("mouseleave", function () { tip.style.display = "none"; });
    });
    // the events, named, as a list
    var h = el("div", "", c);
    h.style.fontWeight = "bold";
    h.textContent = "Events (" + P.events.length + ")";
    var ol = el("ul", "ms-events", c);
    var items = P.events.map(function (ev) {
      var li = el("li", "", ol);
      li.textContent = "▼ " + ev.t.toFixed(2) + " s  " + ev.name;
      li.dataset.t = String(ev.t);
      li.addEventListener("click", function () { seek(ev.t); });
      return li;
    });
    S.state.plots = P.plots.length;
    S.state.monitor = M ? M.segments.length : 0;
    return { views: views, items: items, P: P, k: -2 };
  }

  // the monitor's state at decimated frame i, and its posterior: "monitor tilted (0.93)"
  function monitorText(M, i) {
    var s = M.s[i], p = M.p[i];
    if (s < 0) return "monitor: " + M.no_reading.name;
    return "monitor: " + M.states[s].name + (p === null ? "" : " (" + p.toFixed(2) + ")");
  }

  function monitorLegend(M, parent) {
    var lg = el("div", "ms-legend ms-monitor-legend", parent);
    M.states.forEach(function (st) {
      var sp = el("span", "", lg);
      sp.dataset.state = st.name;
      el("i", "", sp).style.background = st.color;
      sp.appendChild(document.createTextNode(st.name));
    });
    if (M.has_no_reading) {
      var sp = el("span", "", lg);
      sp.dataset.state = M.no_reading.name;
      el("i", "ms-none", sp);
      sp.appendChild(document.createTextNode(M.no_reading.name));
    }
    var sp = el("span", "", lg);
    var line = el("i", "", sp);
    line.style.height = "0";
    line.style.borderTop = "1.5px solid #222";
    line.style.verticalAlign = "middle";
    sp.appendChild(document.createTextNode("posterior of the state"));
  }

  // the monitor's track: a lane of its state's colour per run (the "no reading" stretch
  // hatched), under it a lane with the posterior of that state (0 to 1) over the stage bands
  function drawMonitor(cv, P, box) {
    var M = P.monitor;
    var g = canvas2d(cv, box);
    g.clearRect(0, 0, box.w, box.h);
    var x0 = box.l, x1 = box.w - box.r;
    var top = box.t, mid = top + 16, ptop = mid + 4, bot = box.h - box.b;
    M.segments.forEach(function (sg) {
      var xa = X(box, sg.t0), xb = Math.max(X(box, sg.t1), xa + 0.5);
      if (sg.s < 0) {
        g.fillStyle = "#e6e6e6";
        g.fillRect(xa, top, xb - xa, mid - top);
        g.save();
        g.beginPath(); g.rect(xa, top, xb - xa, mid - top); g.clip();
        g.strokeStyle = "#9a9a9a";
        g.lineWidth = 1;
        for (var x = xa - (mid - top); x < xb; x += 4) {
          g.beginPath(); g.moveTo(x, mid); g.lineTo(x + (mid - top), top); g.stroke();
        }
        g.restore();
      } else {
        g.fillStyle = M.states[sg.s].color;
        g.fillRect(xa, top, xb - xa, mid - top);
      }
    });
    g.strokeStyle = "#999";
    g.lineWidth = 1;
    g.strokeRect(x0 + 0.5, top + 0.5, x1 - x0 - 1, mid - top - 1);
    // the posterior lane: stage bands, time grid, 0 and 1
    stageBands(g, P, box, ptop, bot);
    g.strokeStyle = "#e3e3e3";
    niceTicks(box.t0, box.t1, 6).forEach(function (v) {
      var x = Math.round(X(box, v)) + 0.5;
      g.beginPath(); g.moveTo(x, ptop); g.lineTo(x, bot); g.stroke();
    });
    g.strokeStyle = "#999";
    g.strokeRect(x0 + 0.5, ptop + 0.5, x1 - x0 - 1, bot - ptop - 1);
    g.fillStyle = "#555";
    g.font = "10px sans-serif";
    g.textAlign = "right";
    g.textBaseline = "middle";
    g.fillText("state", x0 - 3, (top + mid) / 2);
    // 0 and 1 a few pixels inside the lane, clear of its border
    function Y(p) { return bot - 4 - p * (bot - ptop - 8); }
    g.fillText("p", x0 - 16, (ptop + bot) / 2);
    g.fillText("1", x0 - 3, Y(1));
    g.fillText("0", x0 - 3, Y(0));
    g.save();
    g.beginPath(); g.rect(x0, ptop, x1 - x0, bot - ptop); g.clip();
    g.strokeStyle = "#222";
    g.lineWidth = 1;
    polyline(g, P, M.p, box, Y);
    g.restore();
    // event marks over the posterior lane
    g.strokeStyle = "#333";
    eventLines(g, P, box, ptop, bot);
    g.fillStyle = "#222";
    g.font = "bold 11px sans-serif";
    g.textAlign = "left";
    g.textBaseline = "top";
    g.fillText(M.title, box.l, 1);
  }

  function drawStrip(cv, P, box) {
    var g = canvas2d(cv, box);
    var top = box.t, bot = box.h - box.b;
    g.font = "10px sans-serif";
    g.textBaseline = "middle";
    g.textAlign = "center";
    P.stages.forEach(function (s) {
      var xa = X(box, s.t0), xb = Math.max(X(box, s.t1), xa + 1);
      g.fillStyle = s.color;
      g.globalAlpha = 0.55;
      g.fillRect(xa, top, xb - xa, bot - top);
      g.globalAlpha = 1;
      g.fillStyle = "#111";
      if (xb - xa > 40) g.fillText(s.short, (xa + xb) / 2, (top + bot) / 2, xb - xa - 4);
    });
    g.fillStyle = "#333";
    P.events.forEach(function (ev) {
      var x = X(box, ev.t);
      g.beginPath(); g.moveTo(x - 3, top - 6); g.lineTo(x + 3, top - 6); g.lineTo(x, top);
      g.closePath(); g.fill();
    });
  }

  function nearest(ts, t) {
    var lo = 0, hi = ts.length - 1;
    while (hi - lo > 1) {
      var mid = (lo + hi) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid;
    }
    return Math.abs(ts[hi] - t) < Math.abs(ts[lo] - t) ? hi : lo;
  }
  function stageAt(P, t) {
    for (var i = 0; i < P.stages.length; i++) {
      var s = P.stages[i];
      if (t >= s.t0 && t < s.t1) return s;
    }
    return P.stages.length ? P.stages[P.stages.length - 1] : null;
  }

  function moveCursor(view, t) {
    if (!view) return;
    view.views.forEach(function (v) {
      v.cur.style.left = X(v.box, t) + "px";
      v.cur.style.display = "block";
      v.cur.dataset.t = String(t);
    });
    view.items.forEach(function (li) {
      li.classList.toggle("ms-passed", parseFloat(li.dataset.t) <= t + 1e-9);
    });
  }

  function paintTrack(root, bg) {
    if (!root || !bg) return;
    var track = root.querySelector(".mantine-Slider-track");
    if (!track || track.dataset.msBands === bg) return;
    track.dataset.msBands = bg;
    track.style.backgroundImage = bg;
    track.style.opacity = "0.85";
    var bar = root.querySelector(".mantine-Slider-bar");
    if (bar) bar.style.opacity = "0.35";
  }

  // the number box beside a Mantine slider (the slider itself holds a hidden <input>)
  var NUMBER_BOX = "input:not([type=hidden])";

  // type a value into a React-controlled <input> as a person would
  function typeInto(input, value) {
    var set = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, "value").set;
    input.focus();
    set.call(input, value);
    input.dispatchEvent(new Event("input", { bubbles: true }));
    input.dispatchEvent(new KeyboardEvent("keydown", { key: "Enter", bubbles: true }));
    input.blur();
    S.state.seeks += 1;
  }

  // --- live mode: the data and the frame come through viser's GUI -------------------------
  var live = null;
  function liveTick() {
    var c = document.querySelector(".multipih-story-root");
    var data = document.querySelector("script.multipih-story-data");
    if (!c || !data) return;
    var id = data.dataset.id;
    if (!live || c.dataset.rendered !== id || !c.querySelector("canvas") ||
        Math.abs((c.clientWidth || 0) - live.views[0].box.w) > 2) {
      if (!c.clientWidth) return; // folder collapsed or not laid out yet
      var P = JSON.parse(data.textContent);
      S.state.payload = id;
      live = render(c, P, function (t) {
        var i = nearest(P.t, t);
        var root = document.getElementById(P.slider);
        var box = root && root.parentElement && root.parentElement.querySelector(NUMBER_BOX);
        if (box) typeInto(box, String(P.k[i]));
      });
    }
    var ro = document.querySelector(".multipih-readout");
    if (ro) {
      var k = parseInt(ro.dataset.k, 10), t = parseFloat(ro.dataset.t);
      if (k !== live.k) {
        live.k = k;
        S.state.k = k;
        S.state.t = t;
        moveCursor(live, t);
      }
    }
    paintTrack(document.getElementById(live.P.slider), live.P.slider_bands);
  }

  // --- export mode: a floating panel follows viser's play bar ------------------------------
  var exp = null;
  function playBar() {
    var th = document.querySelectorAll("[role=slider]");
    for (var i = 0; i < th.length; i++) {
      var root = th[i].closest(".mantine-Slider-root");
      var bar = root && root.parentElement;
      if (bar && bar.querySelector(NUMBER_BOX)) return { thumb: th[i], root: root, bar: bar };
    }
    return null;
  }
  function exportTick() {
    var cfg = S.cfg, P = cfg.payload;
    var panel = document.getElementById("multipih-story-panel");
    if (!panel) {
      if (!document.body) return;
      panel = el("div", "multipih-story", document.body);
      panel.id = "multipih-story-panel";
      var head = el("div", "", panel);
      head.innerHTML = cfg.title;
      var ro = el("div", "ms-readout", panel);  // holds each frame's .multipih-readout
      ro.dataset.k = "-1";
      var body = el("div", "multipih-story-root", panel);
      exp = null;
      panel._ro = ro;
      panel._body = body;
    }
    if (!exp || panel._body.dataset.rendered !== P.id) {
      S.state.payload = P.id;
      exp = render(panel._body, P, function (t) {
        var pb = playBar();
        if (!pb) return;
        // the recorded frame nearest to t, and its time on the play bar
        var i = nearest(cfg.frame_t, t);
        var box = pb.bar.querySelector(NUMBER_BOX);
        if (box) typeInto(box, (i * cfg.frame_dt + 1e-4).toFixed(4));
      });
    }
    var pb = playBar();
    var tp = pb ? parseFloat(pb.thumb.getAttribute("aria-valuenow")) : 0;
    if (!isFinite(tp)) tp = 0;
    var i = Math.min(cfg.readouts.length - 1, Math.max(0, Math.floor(tp / cfg.frame_dt + 1e-6)));
    if (i !== exp.k) {
      exp.k = i;
      panel._ro.innerHTML = cfg.readouts[i];
      S.state.k = cfg.frame_k[i];
      S.state.t = cfg.frame_t[i];
      moveCursor(exp, cfg.frame_t[i]);
    }
    if (pb) paintTrack(pb.root, cfg.bar_bands);
  }

  S.install = function (cfg) {
    // the export's player replays its recording (this call too) when it loops or seeks back:
    // the same story again keeps the panel as it is (no re-render under the pointer)
    var old = S.cfg;
    var same = old && S.timer && old.mode === cfg.mode &&
      ((old.payload && old.payload.id) || "") === ((cfg.payload && cfg.payload.id) || "");
    if (same) return;
    S.cfg = cfg;
    S.state.mode = cfg.mode;
    if (S.timer) clearInterval(S.timer);
    live = null;
    exp = null;
    S.timer = setInterval(function () {
      try {
        if (S.cfg.mode === "export") exportTick(); else liveTick();
      } catch (e) {
        S.state.error = String(e);
      }
    }, 60);
  };
})();
"""

__all__ = ["SOURCE"]

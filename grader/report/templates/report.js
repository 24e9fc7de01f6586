/* quadgrader report: unpack the data, load the plotting library, draw the figures, run the replays.
   The data formats are grader/report/pack.py's and grader/report/library.py's; the replay's
   drawing follows grader/report/replay.py. Plain ES2017, no other dependency. */
(function () {
  "use strict";

  var config = JSON.parse(document.getElementById("report-config").textContent);
  var NAN_CODE = 65535, LEVELS = 65534;

  // ----- what the reader is told when the plots cannot be drawn --------------------------
  function tell(text) {
    var boxes = document.querySelectorAll("div.plots");
    for (var i = 0; i < boxes.length; i++) {
      var p = boxes[i].parentNode.querySelector("p.plot-message.js");
      if (!p) {
        p = document.createElement("p");
        p.className = "plot-message js";
        p.setAttribute("role", "alert");
        boxes[i].parentNode.insertBefore(p, boxes[i]);
      }
      p.textContent = text;
      boxes[i].style.display = "none";
    }
  }

  function Problem(text) { this.text = text; }

  // ----- bytes ---------------------------------------------------------------------------
  function base64Bytes(text) {
    var bin = atob(text.replace(/\s+/g, ""));
    var out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  function inflate(bytes) {
    if (typeof DecompressionStream === "undefined") {
      return Promise.reject(new Problem("This browser cannot unpack the report's plots (it has no " +
        "DecompressionStream). Open the report in a current Chrome, Edge, Firefox or Safari."));
    }
    var stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
    return new Response(stream).arrayBuffer().then(function (b) { return new Uint8Array(b); });
  }

  function hex(buffer) {
    var b = new Uint8Array(buffer), s = "";
    for (var i = 0; i < b.length; i++) s += (b[i] < 16 ? "0" : "") + b[i].toString(16);
    return s;
  }

  // ----- the plotting library --------------------------------------------------------------
  function runLibrary(bytes) {
    var script = document.createElement("script");
    script.textContent = new TextDecoder().decode(bytes);
    document.head.appendChild(script);
    if (typeof window.Plotly === "undefined") throw new Problem("The plotting library did not start.");
  }

  function loadScript(src) {
    return new Promise(function (resolve, reject) {
      var script = document.createElement("script");
      script.src = src;
      script.onload = resolve;
      script.onerror = function () { reject(src); };
      document.head.appendChild(script);
    });
  }

  function library() {
    var lib = config.library;
    if (lib.kind === "legacy") return Promise.resolve();
    if (lib.kind === "inline") {
      return inflate(base64Bytes(document.getElementById("plotting-library").textContent)).then(runLibrary);
    }
    var missing = "The plots of this report need the file " + lib.file + " (" + lib.name + "), which was " +
      "written once for all the reports of its output directory, at " + lib.src + " from this report. " +
      "This copy of the report was moved away from it: put " + lib.file + " beside this index.html " +
      "(or in the folder above it) and reload.";
    // where the report was written, else beside it (a report copied together with the file)
    return loadScript(lib.src).catch(function () { return loadScript(lib.file); })
      .catch(function () { throw new Problem(missing); })
      .then(function () {
        var payload = (window[lib.global] || {})[lib.file];
        if (typeof payload !== "string") throw new Problem(lib.file + " does not hold " + lib.name + ". " + missing);
        return inflate(base64Bytes(payload));
      })
      .then(function (bytes) {
        if (!(window.crypto && crypto.subtle)) {
          throw new Problem("This browser cannot check the plotting library " + lib.file +
                            " (no crypto.subtle here); open the report in a current browser.");
        }
        return crypto.subtle.digest("SHA-256", bytes).then(function (digest) {
          if (hex(digest) !== lib.sha256) {
            throw new Problem(lib.file + " is not the plotting library this report was made with " +
              "(its SHA-256 is " + hex(digest) + ", the report expects " + lib.sha256 + "). " +
              "Grade again to rewrite it, or restore the file from the same grader version.");
          }
          return bytes;
        });
      })
      .then(runLibrary);
  }

  // ----- the data --------------------------------------------------------------------------
  function unpackArray(blob, ref) {
    var offset = ref[0], n = ref[1], lo = ref[2], hi = ref[3];
    var out = new Float64Array(n), code = 0, span = hi - lo;
    for (var i = 0; i < n; i++) {
      code = (code + ((blob[offset + i] << 8) | blob[offset + n + i])) & 0xFFFF;
      out[i] = code === NAN_CODE ? NaN : lo + span * code / LEVELS;
    }
    return out;
  }

  function unpackFloat32(blob, ref) {   // four byte planes of little-endian float32
    var offset = ref[0], n = ref[1], bytes = new Uint8Array(4 * n);
    for (var i = 0; i < n; i++) {
      for (var b = 0; b < 4; b++) bytes[4 * i + b] = blob[offset + b * n + i];
    }
    return new Float32Array(bytes.buffer);
  }

  function float32(text) {
    var bytes = base64Bytes(text);
    return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.length / 4);
  }

  function resolve(value, blob) {
    if (Array.isArray(value)) return value.map(function (v) { return resolve(v, blob); });
    if (value && typeof value === "object") {
      if (value.$p) return unpackArray(blob, value.$p);
      if (value.$f) return unpackFloat32(blob, value.$f);
      if (value.dtype === "f4" && typeof value.bdata === "string") return float32(value.bdata);
      var out = {};
      for (var k in value) out[k] = resolve(value[k], blob);
      return out;
    }
    return value;
  }

  function readSpec(id, blob) { return resolve(JSON.parse(document.getElementById(id).textContent), blob); }

  function dataBlob() {
    var el = document.getElementById("report-data");
    return el ? inflate(base64Bytes(el.textContent)) : Promise.resolve(new Uint8Array(0));
  }

  // ----- the replay ------------------------------------------------------------------------
  function indexOfMeta(gd, role) {
    for (var i = 0; i < gd.data.length; i++) if (gd.data[i].meta === role) return i;
    return -1;
  }

  // the frame showing time t (s); a microsecond's slack, as the frames' times are float32
  function lastFrameAtOrBefore(t, times) {
    var lo = 0, hi = times.length - 1;
    t += 1e-6;
    if (!(t > times[0])) return 0;
    if (t >= times[hi]) return hi;
    while (hi - lo > 1) {
      var mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }

  // body-to-world rotation R of the quaternion (w, x, y, z), as reference/rotations.py:
  // its columns are b1, b2, b3 in world coordinates
  function bodyFrame(q) {
    var w = q[0], x = q[1], y = q[2], z = q[3], n = Math.sqrt(w * w + x * x + y * y + z * z);
    w /= n; x /= n; y /= n; z /= n;
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]];
  }

  function Replay(view, spec, pathDiv, timePlots) {
    var self = this;
    this.view = view;
    this.spec = spec;
    this.gd = pathDiv;
    this.timePlots = timePlots;
    this.times = spec.t;
    this.frame = spec.t.length - 1;
    this.playing = false;
    this.speed = 1;
    this.scale = spec.body_scale;
    this.clock = spec.t[this.frame];
    this.el = {
      play: view.querySelector(".replay-play"), slider: view.querySelector(".replay-slider"),
      speed: view.querySelector(".replay-speed"), scale: view.querySelector(".replay-scale"),
      time: view.querySelector(".replay-time"), error: view.querySelector(".replay-error"),
      rotors: view.querySelector(".replay-rotors"), strip: view.querySelector(".replay-strip")
    };
    var gd = pathDiv;
    this.idx = {};
    ["trail-desired", "trail-actual", "body-arms", "body-front", "body-rotors", "body-thrust", "body-centre"]
      .forEach(function (role) { self.idx[role] = indexOfMeta(gd, role); });
    this.trails = {};
    ["trail-desired", "trail-actual"].forEach(function (role) {
      var tr = gd.data[self.idx[role]];
      self.trails[role] = {x: tr.x, y: tr.y, z: tr.z};
    });
    this.el.play.disabled = false;
    this.el.slider.disabled = false;
    this.el.play.addEventListener("click", function () { self.toggle(); });
    this.el.slider.addEventListener("input", function () { self.seek(parseFloat(self.el.slider.value)); });
    // arrows step one frame, Page Up and Down a second, Home and End to either end
    // (a slider with step="any" has no step of its own)
    this.el.slider.addEventListener("keydown", function (ev) {
      var last = self.times.length - 1, frames = {ArrowLeft: -1, ArrowDown: -1, ArrowRight: 1, ArrowUp: 1};
      var t = self.times[self.frame];
      if (ev.key in frames) {
        var k = Math.min(Math.max(self.frame + frames[ev.key], 0), last);
        t = self.times[k];
      } else if (ev.key === "PageUp" || ev.key === "PageDown") {
        t += ev.key === "PageUp" ? 1 : -1;
      } else if (ev.key === "Home" || ev.key === "End") {
        t = self.times[ev.key === "Home" ? 0 : last];
      } else {
        return;
      }
      ev.preventDefault();
      self.seek(t);
    });
    this.el.speed.addEventListener("change", function () { self.speed = parseFloat(self.el.speed.value); });
    this.el.scale.addEventListener("change", function () { self.scale = parseFloat(self.el.scale.value); self.draw(); });
    var marks = view.querySelectorAll(".replay-mark");
    for (var i = 0; i < marks.length; i++) {
      marks[i].addEventListener("click", function (ev) { self.seek(parseFloat(ev.currentTarget.getAttribute("data-t"))); });
    }
    timePlots.forEach(function (div) {
      div.on("plotly_click", function (ev) {
        if (ev && ev.points && ev.points.length && typeof ev.points[0].x === "number") self.seek(ev.points[0].x);
      });
      // zoom, pan and resizing move the axes: the cursor follows
      div.on("plotly_afterplot", function () { placeCursor(div, self.times[self.frame]); });
      div.on("plotly_relayout", function () { placeCursor(div, self.times[self.frame]); });
    });
    this.drawStrip();
    window.addEventListener("resize", function () { self.drawStrip(); });
    this.draw();
  }

  Replay.prototype.toggle = function () {
    if (this.playing) { this.pause(); return; }
    if (this.frame >= this.times.length - 1) this.clock = this.times[0];   // from the start again
    this.playing = true;
    this.el.play.textContent = "❚❚ Pause";
    this.el.play.setAttribute("aria-label", "pause the flight");
    var self = this, last = null;
    function tick(now) {
      if (!self.playing) return;
      if (last !== null) self.clock += (now - last) / 1000 * self.speed;
      last = now;
      var end = self.times[self.times.length - 1];
      if (self.clock >= end) { self.clock = end; self.setFrame(self.times.length - 1); self.pause(); return; }
      self.setFrame(lastFrameAtOrBefore(self.clock, self.times));
      window.requestAnimationFrame(tick);
    }
    this.setFrame(lastFrameAtOrBefore(this.clock, this.times));
    window.requestAnimationFrame(tick);
  };

  Replay.prototype.pause = function () {
    this.playing = false;
    this.el.play.textContent = "▶ Play";
    this.el.play.setAttribute("aria-label", "play the flight");
  };

  Replay.prototype.seek = function (t) {
    if (!isFinite(t)) return;
    this.clock = Math.min(Math.max(t, this.times[0]), this.times[this.times.length - 1]);
    this.setFrame(lastFrameAtOrBefore(this.clock, this.times), true);
  };

  Replay.prototype.setFrame = function (k, now) {
    if (k === this.frame && !now) return;
    this.frame = k;
    this.draw();
  };

  Replay.prototype.body = function (k) {
    var s = this.spec, q = [s.quat[0][k], s.quat[1][k], s.quat[2][k], s.quat[3][k]];
    var a = this.trails["trail-actual"], c = [a.x[k], a.y[k], a.z[k]];
    var empty = {arms: [[], [], []], front: [[], [], []], rotors: [[], [], []], colours: [], thrust: [[], [], []], centre: [[], [], []]};
    if (!(isFinite(c[0]) && isFinite(c[1]) && isFinite(c[2]) && isFinite(q[0]) && isFinite(q[1]) && isFinite(q[2]) && isFinite(q[3]))) {
      return empty;
    }
    var R = bodyFrame(q), L = s.arm_length * this.scale;
    var b1 = [R[0][0], R[1][0], R[2][0]], b2 = [R[0][1], R[1][1], R[2][1]], b3 = [R[0][2], R[1][2], R[2][2]];
    function at(u, v, du, dv) { return [c[0] + du * u[0] + dv * v[0], c[1] + du * u[1] + dv * v[1], c[2] + du * u[2] + dv * v[2]]; }
    var rotorsAt = [at(b1, b2, L, 0), at(b1, b2, 0, L), at(b1, b2, -L, 0), at(b1, b2, 0, -L)];
    function line(points) {
      var xyz = [[], [], []];
      points.forEach(function (p) { for (var i = 0; i < 3; i++) xyz[i].push(p === null ? NaN : p[i]); });
      return xyz;
    }
    var out = {arms: line([rotorsAt[0], rotorsAt[2], null, rotorsAt[1], rotorsAt[3]]),
               front: line([c, rotorsAt[0]]), centre: line([c])};
    var disc = [], colours = [], radius = 0.45 * L, steps = 20;
    for (var r = 0; r < 4; r++) {
      var speed = s.rotors[r][k], p0 = rotorsAt[r];
      for (var j = 0; j <= steps; j++) {
        var th = 2 * Math.PI * j / steps, cs = radius * Math.cos(th), sn = radius * Math.sin(th);
        disc.push([p0[0] + cs * b1[0] + sn * b2[0], p0[1] + cs * b1[1] + sn * b2[1], p0[2] + cs * b1[2] + sn * b2[2]]);
        colours.push(speed);
      }
      disc.push(null);
      colours.push(speed);
    }
    out.rotors = line(disc);
    out.colours = colours;
    var f = s.thrust[k], reach = isFinite(f) && s.weight > 0 ? 2 * L * f / s.weight : 0;
    out.thrust = line([c, [c[0] + reach * b3[0], c[1] + reach * b3[1], c[2] + reach * b3[2]]]);
    return out;
  };

  Replay.prototype.draw = function () {
    var k = this.frame, s = this.spec, t = this.times[k], idx = this.idx, body = this.body(k);
    var d = this.trails["trail-desired"], a = this.trails["trail-actual"], n = k + 1;
    var traces = [idx["trail-desired"], idx["trail-actual"], idx["body-arms"], idx["body-front"],
                  idx["body-rotors"], idx["body-thrust"], idx["body-centre"]];
    var parts = [[d.x.subarray(0, n), d.y.subarray(0, n), d.z.subarray(0, n)],
                 [a.x.subarray(0, n), a.y.subarray(0, n), a.z.subarray(0, n)],
                 body.arms, body.front, body.rotors, body.thrust, body.centre];
    var rotorText = [0, 1, 2, 3].map(function (r) { return isFinite(s.rotors[r][k]) ? s.rotors[r][k].toFixed(0) : "—"; }).join(" ");
    var err = s.error[k];
    var update = {
      x: parts.map(function (p) { return p[0]; }), y: parts.map(function (p) { return p[1]; }),
      z: parts.map(function (p) { return p[2]; }),
      // undefined: leave that trace's value as it is
      "line.color": traces.map(function (i, j) { return j === 4 ? body.colours : undefined; }),
      text: traces.map(function (i, j) { return j === 6 ? ["quadrotor at t = " + t.toFixed(3) + " s"] : undefined; })
    };
    window.Plotly.restyle(this.gd, update, traces);
    this.el.time.textContent = t.toFixed(3) + " s";
    this.el.error.textContent = isFinite(err) ? err.toFixed(4) + " m" : "—";
    this.el.rotors.textContent = rotorText;
    this.el.slider.value = String(t);
    this.view.setAttribute("data-time", String(t));
    this.moveCursors();
  };

  // the cursor on the time plots: a line over each subplot's plot area at the replay's time,
  // placed from the axes plotly laid out (moving a layout shape would recompute the figure)
  function placeCursor(div, t) {
    var fl = div._fullLayout;
    if (!fl || !fl._plots) return;
    var lines = div.replayCursors || (div.replayCursors = {});
    Object.keys(fl._plots).forEach(function (id) {
      var xa = fl._plots[id].xaxis, ya = fl._plots[id].yaxis, el = lines[id];
      if (!xa || !ya || typeof xa.l2p !== "function") return;
      if (!el) {
        el = lines[id] = document.createElement("div");
        el.className = "replay-cursor";
        div.appendChild(el);
      }
      var x = xa._offset + xa.l2p(t), inside = x >= xa._offset - 0.5 && x <= xa._offset + xa._length + 0.5;
      el.style.left = x.toFixed(1) + "px";
      el.style.top = ya._offset + "px";
      el.style.height = ya._length + "px";
      el.style.display = inside ? "block" : "none";
      el.setAttribute("data-time", String(t));
    });
  }

  Replay.prototype.moveCursors = function () {
    var t = this.times[this.frame];
    this.timePlots.forEach(function (div) { placeCursor(div, t); });
  };

  // the position error over the whole flight, under the slider, with the marks' instants
  Replay.prototype.drawStrip = function () {
    var canvas = this.el.strip, s = this.spec, width = canvas.clientWidth, height = canvas.clientHeight;
    if (!width) return;
    var ratio = window.devicePixelRatio || 1;
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(height * ratio);
    var g = canvas.getContext("2d");
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, width, height);
    var times = this.times, err = s.error, top = 0, i;
    for (i = 0; i < err.length; i++) if (isFinite(err[i]) && err[i] > top) top = err[i];
    var span = s.duration || 1;   // the slider runs from 0 to the duration
    function x(t) { return 8 + (width - 16) * t / span; }
    g.fillStyle = "rgba(31, 95, 191, 0.25)";
    g.strokeStyle = "#1f5fbf";
    g.beginPath();
    g.moveTo(x(times[0]), height);
    for (i = 0; i < err.length; i++) g.lineTo(x(times[i]), height - 2 - (height - 4) * (isFinite(err[i]) && top > 0 ? err[i] / top : 0));
    g.lineTo(x(times[times.length - 1]), height);
    g.closePath();
    g.fill();
    g.stroke();
    s.marks.forEach(function (m) {
      g.strokeStyle = m.kind === "fail" ? "#c62828" : (m.kind === "pass" ? "#2e7d32" : "#5f6b7a");
      g.beginPath(); g.moveTo(x(m.t), 0); g.lineTo(x(m.t), height); g.stroke();
    });
    g.fillStyle = "#5f6b7a";
    g.font = "11px system-ui, sans-serif";
    g.fillText("position error, largest " + top.toFixed(4) + " m", 12, 11);
  };

  // ----- drawing ---------------------------------------------------------------------------
  function draw(blob) {
    var plotConfig = {responsive: true, displaylogo: false};
    var divs = document.querySelectorAll("div.plot[data-figure]"), specs = {}, drawn = [];
    for (var i = 0; i < divs.length; i++) {
      var id = divs[i].getAttribute("data-figure"), spec = readSpec(id, blob);
      specs[id] = spec;
      drawn.push(window.Plotly.newPlot(divs[i], spec.data, spec.layout, plotConfig));
    }
    return Promise.all(drawn).then(function () {
      var views = document.querySelectorAll("div.replay-view[data-replay]");
      for (var j = 0; j < views.length; j++) {
        var view = views[j], pathDiv = view.querySelector("div.plot[data-figure]");
        var section = view.closest("section");
        var timePlots = Array.prototype.slice.call(section.querySelectorAll("div.plot[data-figure]"))
          .filter(function (d) { return d !== pathDiv; });
        view.replay = new Replay(view, readSpec(view.getAttribute("data-replay"), blob), pathDiv, timePlots);
      }
      document.documentElement.setAttribute("data-report", "drawn");
    });
  }

  Promise.all([library(), dataBlob()])
    .then(function (done) { return draw(done[1]); })
    .catch(function (problem) {
      document.documentElement.setAttribute("data-report", "failed");
      if (problem instanceof Problem) { tell(problem.text); return; }
      tell("The plots could not be drawn: " + problem);
      throw problem;
    });
})();

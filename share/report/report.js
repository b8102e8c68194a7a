// The gaittune report page: the replayed trot in 3D (three.js r111, the global THREE, with THREE.OrbitControls)
// and the tuning's plots, drawn by the small canvas plotter below. The data (REPORT_DATA, src/report/report.cpp):
//   meta        problem, controller, the replay's run summary
//   robot       shapes in body coordinates {b: body, type: box|sphere|cylinder|capsule, size|radius|length, p, q}
//   anim        fps, n samples: t[n], pose[n][bodies][px py pz qx qy qz qw] (world), foot[n][feet][xyz],
//               grf[n][feet][xyz] (N, ground on the robot), contact[n][feet], cmd[n], vx[n] (all flattened)
//   terrain     flat | slope | steps (one height per cell) | noise (heights at the lattice points)
//   figs        fig9 {t, roll, roll_des, pitch, pitch_des} (deg), fig11 {t, lf, rh (xyz flattened, N)}
//   convergence {evaluation, objective, best, feasible, stage}; params [{name, unit, lo, hi, log, initial, best}]
//   cycle       {stable, verdict, max, multipliers [[re, im]]} when a cycle analysis was in the folder
// URL options (report.html?t=5&rate=0.5#fig9, the hash a panel to show): t start time (s), rate, paused=1, loop=0 (stop at the end), probe=1
// (the test's pixel read-back).
(function () {
  'use strict';

  // ---------------------------------------------------------------------------------------------------------
  // Status for the browser test: errors, frames drawn, animation time, points per plot, pixel facts (probe=1).
  const status = { errors: [], frames: 0, time: null, plots: {}, ready: false };
  const statusEl = document.getElementById('status');
  function writeStatus() { statusEl.textContent = JSON.stringify(status); }
  function fail(msg) {
    console.error('report: ' + msg);  // recorded in status.errors by the hook below
    writeStatus();
  }
  window.addEventListener('error', function (e) { fail(e.message || e); });
  // three.js reports shader and API problems on the console: count them as the page's errors and warnings.
  status.warnings = [];
  const consoleError = console.error.bind(console), consoleWarn = console.warn.bind(console);
  console.error = function () {
    status.errors.push(Array.prototype.join.call(arguments, ' '));
    consoleError.apply(null, arguments);
  };
  console.warn = function () {
    status.warnings.push(Array.prototype.join.call(arguments, ' '));
    consoleWarn.apply(null, arguments);
  };

  const D = JSON.parse(document.getElementById('report-data').textContent);
  const url = new URLSearchParams(location.search);
  const probe = url.get('probe') === '1';

  // ---------------------------------------------------------------------------------------------------------
  // Small helpers.
  function el(tag, attrs, parent) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) {
      if (k === 'text') e.textContent = attrs[k];
      else e.setAttribute(k, attrs[k]);
    }
    if (parent) parent.appendChild(e);
    return e;
  }
  function fmt(v, digits) {
    if (v === null || v === undefined || !isFinite(v)) return '–';
    const a = Math.abs(v);
    if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(Math.max(0, (digits || 4) - 1));
    return Number(v.toPrecision(digits || 4)).toString();
  }
  const finite = (v) => v !== null && v !== undefined && isFinite(v);

  // ---------------------------------------------------------------------------------------------------------
  // The plotter: axes scaled to the data, legend above the plot area (never on the curves), a read-out of the
  // nearest sample under the mouse, drag to zoom x, double-click to reset, click to seek the animation (time
  // plots). spec: {title, xlabel, ylabel, logy, equal, height, series: [{x, y, label, color, mode: line|points|
  // steps, dash, width}], draw(ctx, X, Y): extra drawing, time: true when x is the animation's time}.
  const plots = [];
  function Plot(parent, name, spec) {
    this.name = name;
    this.spec = spec;
    this.canvas = el('canvas', { class: 'plot' }, parent);
    this.height = spec.height || 190;
    this.canvas.style.height = this.height + 'px';
    this.zoom = null;
    this.mouse = null;
    this.drag = null;
    this.cursor = null;
    const self = this;
    this.canvas.addEventListener('mousemove', function (e) {
      const r = self.canvas.getBoundingClientRect();
      self.mouse = [e.clientX - r.left, e.clientY - r.top];
      if (self.drag) self.drag[1] = self.mouse[0];
      self.draw();
    });
    this.canvas.addEventListener('mouseleave', function () { self.mouse = null; self.draw(); });
    this.canvas.addEventListener('mousedown', function (e) {
      const r = self.canvas.getBoundingClientRect();
      self.drag = [e.clientX - r.left, e.clientX - r.left];
    });
    this.canvas.addEventListener('mouseup', function () {
      if (!self.drag || !self.X) return;
      const a = Math.min(self.drag[0], self.drag[1]), b = Math.max(self.drag[0], self.drag[1]);
      if (b - a > 5) self.zoom = [self.X.inv(a), self.X.inv(b)];
      else if (self.spec.time && self.onSeek) self.onSeek(self.X.inv(a));
      self.drag = null;
      self.draw();
    });
    this.canvas.addEventListener('dblclick', function () { self.zoom = null; self.draw(); });
    plots.push(this);
  }
  function niceTicks(lo, hi, n) {
    const span = hi - lo;
    if (!(span > 0)) return [lo];
    const step0 = span / n, mag = Math.pow(10, Math.floor(Math.log10(step0)));
    const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= 0.75 * step0);  // a little denser than asked
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) out.push(Math.abs(v) < 1e-12 * span ? 0 : v);
    return out;
  }
  // Ticks of a log axis (lo, hi: log10 of the range): 1, 2, 5 times the powers of ten, or the powers alone when
  // the range spans many decades.
  function logTicks(lo, hi) {
    const out = [], mult = hi - lo > 3 ? [1] : [1, 2, 5];
    for (let e = Math.floor(lo); e <= Math.ceil(hi); e++)
      for (const m of mult) {
        const v = e + Math.log10(m);
        if (v >= lo && v <= hi) out.push(v);
      }
    return out.length >= 2 ? out : niceTicks(lo, hi, 3);
  }
  Plot.prototype.draw = function () {
    const spec = this.spec, c = this.canvas, dpr = window.devicePixelRatio || 1;
    const W = c.clientWidth || 400, H = this.height;
    if (c.width !== Math.round(W * dpr) || c.height !== Math.round(H * dpr)) {
      c.width = Math.round(W * dpr);
      c.height = Math.round(H * dpr);
    }
    const ctx = c.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, W, H);
    ctx.font = '11px system-ui, sans-serif';
    // the legend's rows first: the plot area starts below them
    const legend = spec.series.filter((s) => s.label);
    let lx = 50, ly = 14, rows = 1;
    const place = [];
    for (const s of legend) {
      const w = ctx.measureText(s.label).width + 30;
      if (lx + w > W - 8 && lx > 50) { lx = 50; ly += 14; rows++; }
      place.push([s, lx, ly]);
      lx += w;
    }
    const m = { l: 50, r: 10, t: 8 + rows * 14, b: spec.xlabel ? 30 : 18 };
    const pw = W - m.l - m.r, ph = H - m.t - m.b;
    // ranges from the data (the zoomed x range when zoomed)
    let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
    const ty = spec.logy ? (v) => (v > 0 ? Math.log10(v) : NaN) : (v) => v;
    for (const s of spec.series)
      for (let i = 0; i < s.x.length; i++) {
        const x = s.x[i], y = ty(s.y[i]);
        if (!finite(x) || !finite(y)) continue;
        if (x < xmin) xmin = x;
        if (x > xmax) xmax = x;
      }
    if (this.zoom) { xmin = this.zoom[0]; xmax = this.zoom[1]; }
    for (const s of spec.series)
      for (let i = 0; i < s.x.length; i++) {
        const x = s.x[i], y = ty(s.y[i]);
        if (!finite(x) || !finite(y) || x < xmin || x > xmax) continue;
        if (y < ymin) ymin = y;
        if (y > ymax) ymax = y;
      }
    if (spec.range) {  // fixed parts of the range (the unit circle must fit)
      xmin = Math.min(xmin, spec.range[0]); xmax = Math.max(xmax, spec.range[1]);
      ymin = Math.min(ymin, spec.range[2]); ymax = Math.max(ymax, spec.range[3]);
    }
    if (!finite(xmin)) { xmin = 0; xmax = 1; }
    if (!finite(ymin)) { ymin = 0; ymax = 1; }
    if (xmax === xmin) { xmin -= 0.5; xmax += 0.5; }
    if (ymax === ymin) { ymin -= 0.5; ymax += 0.5; }
    const pad = 0.05 * (ymax - ymin);
    ymin -= pad; ymax += pad;
    if (spec.equal) {  // one unit is as long on both axes (circles stay round)
      const sx = pw / (xmax - xmin), sy = ph / (ymax - ymin), s = Math.min(sx, sy);
      const cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
      xmin = cx - pw / s / 2; xmax = cx + pw / s / 2; ymin = cy - ph / s / 2; ymax = cy + ph / s / 2;
    }
    const X = (v) => m.l + (v - xmin) / (xmax - xmin) * pw;
    X.inv = (p) => xmin + (p - m.l) / pw * (xmax - xmin);
    const Y = (v) => m.t + ph - (ty(v) - ymin) / (ymax - ymin) * ph;
    Y.lin = (v) => m.t + ph - (v - ymin) / (ymax - ymin) * ph;
    this.X = X;
    // frame, grid and ticks
    ctx.strokeStyle = '#e3e3e3';
    ctx.fillStyle = '#555';
    ctx.lineWidth = 1;
    ctx.textAlign = 'center';
    for (const v of niceTicks(xmin, xmax, Math.max(2, pw / 80))) {
      ctx.beginPath(); ctx.moveTo(X(v), m.t); ctx.lineTo(X(v), m.t + ph); ctx.stroke();
      ctx.fillText(fmt(v, 3), X(v), m.t + ph + 12);
    }
    ctx.textAlign = 'right';
    for (const v of spec.logy ? logTicks(ymin, ymax) : niceTicks(ymin, ymax, Math.max(3, ph / 32))) {
      const p = Y.lin(v);
      ctx.beginPath(); ctx.moveTo(m.l, p); ctx.lineTo(m.l + pw, p); ctx.stroke();
      ctx.fillText(spec.logy ? fmt(Math.pow(10, v), 3) : fmt(v, 3), m.l - 4, p + 4);
    }
    ctx.strokeStyle = '#999';
    ctx.strokeRect(m.l, m.t, pw, ph);
    ctx.textAlign = 'center';
    if (spec.xlabel) ctx.fillText(spec.xlabel, m.l + pw / 2, H - 4);
    if (spec.ylabel) {
      ctx.save(); ctx.translate(11, m.t + ph / 2); ctx.rotate(-Math.PI / 2); ctx.fillText(spec.ylabel, 0, 0); ctx.restore();
    }
    // the data, clipped to the plot area; count what is drawn
    ctx.save();
    ctx.beginPath(); ctx.rect(m.l, m.t, pw, ph); ctx.clip();
    if (spec.draw) spec.draw(ctx, X, Y.lin);
    let drawn = 0;
    for (const s of spec.series) {
      ctx.strokeStyle = ctx.fillStyle = s.color || '#1f77b4';
      ctx.lineWidth = s.width || 1.5;
      ctx.setLineDash(s.dash || []);
      if (s.mode === 'points') {
        for (let i = 0; i < s.x.length; i++) {
          const x = s.x[i], y = s.y[i];
          if (!finite(x) || !finite(ty(y)) || x < xmin || x > xmax) continue;
          ctx.beginPath(); ctx.arc(X(x), Y(y), s.radius || 2.5, 0, 2 * Math.PI);
          if (s.hollow) ctx.stroke(); else ctx.fill();
          drawn++;
        }
      } else {
        let pen = false, last = null;
        ctx.beginPath();
        for (let i = 0; i < s.x.length; i++) {
          const x = s.x[i], y = s.y[i];
          if (!finite(x) || !finite(ty(y))) { pen = false; continue; }  // a gap (e.g. set-points off in flight)
          const px = X(x), py = Y(y);
          if (!pen) ctx.moveTo(px, py);
          else if (s.mode === 'steps') { ctx.lineTo(px, last); ctx.lineTo(px, py); }
          else ctx.lineTo(px, py);
          pen = true;
          last = py;
          if (x >= xmin && x <= xmax) drawn++;
        }
        ctx.stroke();
      }
    }
    ctx.setLineDash([]);
    // the animation's time
    if (spec.time && this.cursor !== null && this.cursor >= xmin && this.cursor <= xmax) {
      ctx.strokeStyle = '#d62728'; ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(X(this.cursor), m.t); ctx.lineTo(X(this.cursor), m.t + ph); ctx.stroke();
    }
    if (this.drag) {
      ctx.fillStyle = 'rgba(31,119,180,0.15)';
      ctx.fillRect(Math.min(this.drag[0], this.drag[1]), m.t, Math.abs(this.drag[1] - this.drag[0]), ph);
    }
    ctx.restore();
    // legend
    ctx.textAlign = 'left';
    for (const [s, x, y] of place) {
      ctx.strokeStyle = ctx.fillStyle = s.color || '#1f77b4';
      ctx.setLineDash(s.dash || []);
      ctx.lineWidth = 2;
      if (s.mode === 'points') { ctx.beginPath(); ctx.arc(x + 9, y - 4, 3, 0, 2 * Math.PI); ctx.fill(); }
      else { ctx.beginPath(); ctx.moveTo(x, y - 4); ctx.lineTo(x + 18, y - 4); ctx.stroke(); }
      ctx.setLineDash([]);
      ctx.fillStyle = '#333';
      ctx.fillText(s.label, x + 22, y);
    }
    // read-out of the samples nearest the mouse's x
    if (this.mouse && this.mouse[0] >= m.l && this.mouse[0] <= m.l + pw) {
      const xv = X.inv(this.mouse[0]);
      const lines = [(spec.xlabel || 'x') + ' ' + fmt(xv, 5)];
      for (const s of spec.series) {
        if (!s.label || !s.x.length) continue;
        let best = -1, d = Infinity;
        for (let i = 0; i < s.x.length; i++) {
          const e = Math.abs(s.x[i] - xv);
          if (e < d && finite(s.y[i])) { d = e; best = i; }
        }
        if (best >= 0) lines.push(s.label + ': ' + fmt(s.y[best], 4));
      }
      const bw = Math.max.apply(null, lines.map((l) => ctx.measureText(l).width)) + 10;
      const bx = Math.min(this.mouse[0] + 10, W - bw - 2), by = m.t + 4;
      ctx.fillStyle = 'rgba(255,255,255,0.92)'; ctx.strokeStyle = '#bbb';
      ctx.fillRect(bx, by, bw, lines.length * 13 + 6); ctx.strokeRect(bx, by, bw, lines.length * 13 + 6);
      ctx.fillStyle = '#222';
      lines.forEach((l, i) => ctx.fillText(l, bx + 5, by + 14 + i * 13));
      ctx.strokeStyle = '#aaa';
      ctx.beginPath(); ctx.moveTo(this.mouse[0], m.t); ctx.lineTo(this.mouse[0], m.t + ph); ctx.stroke();
    }
    if (status.plots[this.name] === undefined || !this.zoom) status.plots[this.name] = drawn;
    return drawn;
  };

  // ---------------------------------------------------------------------------------------------------------
  // The right column: what was tuned, then the plots.
  const right = document.getElementById('right');
  function panel(id, title, note) {
    const p = el('div', { class: 'panel', id: id }, right);
    el('h2', { text: title }, p);
    if (note) el('p', { class: 'note', text: note }, p);
    return p;
  }
  const meta = D.meta || {}, run = meta.run || {};
  {
    const p = panel('summary', 'gaittune report: ' + meta.problem);
    const t = el('table', { class: 'kv' }, p);
    const row = (k, v) => { const r = el('tr', {}, t); el('td', { text: k }, r); el('td', { text: v }, r); };
    row('controller / algorithm', meta.controller + ' / ' + meta.algorithm);
    row('best objective', fmt(meta.objective, 5) + (meta.feasible ? ' (feasible: no run fell)' : ' (infeasible)') +
        (meta.stages > 1 ? ', stage ' + meta.stage + ' of ' + meta.stages + ' at ' + fmt(meta.stage_speed_m_s) + ' m/s' : ''));
    row('animated replay', meta.replay + ': scenario ' + run.scenario + ', seed ' + run.perturb_seed + ', ' +
        fmt(run.duration_s) + ' s at ' + fmt(run.commanded_speed_m_s) + ' m/s');
    row('replay result', (run.fell ? 'fell after ' + fmt(run.survived_s) + ' s (' + run.fall_reason + ')' : 'no fall') +
        ', mean v_x ' + fmt(run.mean_speed_x) + ' m/s, ' + run.steps + ' steps, stance roll/pitch error RMS ' +
        fmt(run.stance_roll_err_rms_deg, 3) + '/' + fmt(run.stance_pitch_err_rms_deg, 3) + ' deg' +
        (finite(run.touchdown_spread_mean_ms) ? ', a pair\'s feet land ' + fmt(run.touchdown_spread_mean_ms, 3) +
         ' ms apart (mean)' : ''));
    row('robot', D.robot.name + ', ' + fmt(D.robot.mass_kg) + ' kg, ' + D.robot.bodies.length + ' bodies; terrain ' + D.terrain.spec);
    row('written', meta.generated_utc + ' (tuned ' + meta.created_utc + ', gaittune ' + meta.project_version + ')');
  }
  const A = D.anim, nf = D.robot.feet.length, nb = D.robot.bodies.length;
  const timePlots = [];
  {
    const p = panel('speed', 'Speed over the replay', 'The torso\'s world v_x against the command; click a plot with a time axis to move the animation there, drag to zoom, double-click to reset.');
    timePlots.push(new Plot(p, 'speed', {
      xlabel: 'time (s)', ylabel: 'v_x (m/s)', time: true, height: 170,
      series: [{ x: A.t, y: A.vx, label: 'world v_x', color: '#1f77b4' },
               { x: A.t, y: A.cmd, label: 'command', color: '#2a9d3a', dash: [6, 4] }] }));
  }
  if (D.figs && D.figs.fig9) {
    const f = D.figs.fig9;
    const p = panel('fig9', 'Fig. 9: roll and pitch tracking (last 2.5 steps)', 'Desired values exist only in stance, when the torso controller acts (cf. the paper\'s Fig. 9; fig9.png of the replay).');
    timePlots.push(new Plot(p, 'fig9_roll', { xlabel: 'time (s)', ylabel: 'roll (deg)', time: true, height: 160,
      series: [{ x: f.t, y: f.roll, label: 'roll', color: '#1f77b4' },
               { x: f.t, y: f.roll_des, label: 'desired (stance)', color: '#d62728', width: 2.5 }] }));
    timePlots.push(new Plot(p, 'fig9_pitch', { xlabel: 'time (s)', ylabel: 'pitch (deg)', time: true, height: 160,
      series: [{ x: f.t, y: f.pitch, label: 'pitch', color: '#1f77b4' },
               { x: f.t, y: f.pitch_des, label: 'desired (stance)', color: '#d62728', width: 2.5 }] }));
  }
  if (D.figs && D.figs.fig11) {
    const f = D.figs.fig11;
    const p = panel('fig11', 'Fig. 11: ground reaction forces over one stance of LF+RH', 'The last complete stance of the pair (cf. the paper\'s Fig. 11; fig11.png of the replay).');
    ['x', 'y', 'z'].forEach(function (a, k) {
      const lf = f.t.map((_, i) => f.lf[3 * i + k]), rh = f.t.map((_, i) => f.rh[3 * i + k]);
      timePlots.push(new Plot(p, 'fig11_' + a, { xlabel: k === 2 ? 'time (s)' : '', ylabel: 'F_' + a + ' (N)', time: true, height: 130,
        series: [{ x: f.t, y: lf, label: 'LF', color: '#1f77b4' }, { x: f.t, y: rh, label: 'RH', color: '#ff7f0e', dash: [6, 3] }] }));
    });
  }
  if (D.convergence) {
    const c = D.convergence;
    const p = panel('convergence', 'Convergence of the tuning', 'Each evaluation\'s objective (log scale) and the best so far' +
        (c.feasible.some((v) => !v) ? '; hollow: infeasible (a run fell, penalised)' : '') + '.');
    const feas = (want) => c.objective.map((v, i) => (!!c.feasible[i] === want ? v : NaN));
    new Plot(p, 'convergence', { xlabel: 'evaluation', ylabel: 'objective', logy: true, height: 200,
      series: [{ x: c.evaluation, y: feas(true), label: 'objective', color: '#1f77b4', mode: 'points' },
               { x: c.evaluation, y: feas(false), label: 'infeasible', color: '#d62728', mode: 'points', hollow: true },
               { x: c.evaluation, y: c.best, label: 'best so far', color: '#222', mode: 'steps', width: 2 }] });
  }
  if (D.params && D.params.length) {
    const p = panel('params', 'Tuned parameters against their bounds', 'Each bar spans the search bounds (log-scaled parameters on a log axis); hollow: the initial value, filled: the best.');
    const c = el('canvas', { class: 'plot' }, p);
    const rowH = 26, H = 14 + rowH * D.params.length;
    c.style.height = H + 'px';
    const drawParams = function () {
      const dpr = window.devicePixelRatio || 1, W = c.clientWidth || 400;
      c.width = Math.round(W * dpr); c.height = Math.round(H * dpr);
      const ctx = c.getContext('2d');
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.font = '11px system-ui, sans-serif';
      const x0 = Math.min(190, W * 0.38), x1 = W - 120;
      let drawn = 0;
      D.params.forEach(function (q, i) {
        const y = 10 + rowH * i + rowH / 2;
        const pos = (v) => {
          const f = q.log ? (Math.log(v) - Math.log(q.lo)) / (Math.log(q.hi) - Math.log(q.lo)) : (v - q.lo) / (q.hi - q.lo);
          return x0 + Math.max(0, Math.min(1, f)) * (x1 - x0);
        };
        ctx.fillStyle = '#333'; ctx.textAlign = 'right';
        ctx.fillText(q.name + (D.meta.stages > 1 ? ' [' + fmt(q.speed) + ' m/s]' : ''), x0 - 8, y + 4);
        ctx.fillStyle = '#e8e8e4'; ctx.fillRect(x0, y - 5, x1 - x0, 10);
        ctx.fillStyle = '#777'; ctx.textAlign = 'center'; ctx.font = '9px system-ui, sans-serif';
        ctx.fillText(fmt(q.lo, 3), x0, y + 15); ctx.fillText(fmt(q.hi, 3), x1, y + 15);
        ctx.font = '11px system-ui, sans-serif';
        if (finite(q.initial)) {
          ctx.strokeStyle = '#555'; ctx.lineWidth = 1.5;
          ctx.beginPath(); ctx.arc(pos(q.initial), y, 5, 0, 2 * Math.PI); ctx.stroke(); drawn++;
        }
        ctx.fillStyle = '#1f77b4';
        ctx.beginPath(); ctx.arc(pos(q.best), y, 4.5, 0, 2 * Math.PI); ctx.fill(); drawn++;
        ctx.fillStyle = '#222'; ctx.textAlign = 'left';
        ctx.fillText(fmt(q.best, 4) + (q.unit && q.unit !== '1' ? ' ' + q.unit : ''), x1 + 10, y + 4);  // '1': no unit
      });
      status.plots.params = drawn;
    };
    plots.push({ draw: drawParams });
  }
  {
    const cy = D.cycle;
    const p = panel('cycle', 'Limit cycle: Floquet multipliers', cy ? (cy.verdict || '') :
        'No cycle analysis in this folder: run gaittune cycle on its best.yaml, then gaittune report again.');
    if (cy) {
      const re = cy.multipliers.map((m) => m[0]), im = cy.multipliers.map((m) => m[1]);
      const circle = function (ctx, X, Y) {
        ctx.strokeStyle = '#999'; ctx.lineWidth = 1; ctx.setLineDash([4, 3]);
        ctx.beginPath();
        for (let k = 0; k <= 128; k++) {
          const a = 2 * Math.PI * k / 128;
          if (k) ctx.lineTo(X(Math.cos(a)), Y(Math.sin(a))); else ctx.moveTo(X(1), Y(0));
        }
        ctx.stroke(); ctx.setLineDash([]);
        ctx.beginPath(); ctx.moveTo(X(-1e3), Y(0)); ctx.lineTo(X(1e3), Y(0)); ctx.moveTo(X(0), Y(-1e3)); ctx.lineTo(X(0), Y(1e3)); ctx.stroke();
      };
      const out = cy.multipliers.map((m) => Math.hypot(m[0], m[1]) >= 1);
      new Plot(p, 'cycle', { xlabel: 'Re λ', ylabel: 'Im λ', equal: true, height: 260, draw: circle,
        range: [-1.1, 1.1, -1.1, 1.1],  // the unit circle always, the multipliers wherever they are
        series: [{ x: re.map((v, i) => (out[i] ? NaN : v)), y: im, label: 'inside the unit circle', color: '#1f77b4', mode: 'points', radius: 3.5 },
                 { x: re.map((v, i) => (out[i] ? v : NaN)), y: im, label: '|λ| ≥ 1 (grows)', color: '#d62728', mode: 'points', radius: 3.5 }] });
      el('p', { class: 'note', text: (cy.stable ? 'stable' : 'not stable') + ', max |λ| ' + fmt(cy.max, 4) +
          (finite(cy.speed_m_s) ? ' at ' + fmt(cy.speed_m_s) + ' m/s' : '') }, p);
    }
  }

  // ---------------------------------------------------------------------------------------------------------
  // The 3D view. World z is up (the simulator's frame); three.js is told so through the camera's up vector.
  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdde6ee);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 300);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.65);
  sun.position.set(3, -4, 8);
  scene.add(sun);

  // Ground: a checkerboard (motion is visible against it), or the terrain's own surface.
  const T = D.terrain;
  const groundColor = (h) => { const g = 0.70 + 2 * h; return new THREE.Color(g, g, g * 0.96); };
  function checker() {
    const cv = document.createElement('canvas');
    cv.width = cv.height = 64;
    const g = cv.getContext('2d');
    g.fillStyle = '#bfc1ba'; g.fillRect(0, 0, 64, 64);
    g.fillStyle = '#a9aba4'; g.fillRect(0, 0, 32, 32); g.fillRect(32, 32, 32, 32);
    const tex = new THREE.CanvasTexture(cv);
    tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
    tex.magFilter = THREE.NearestFilter;
    return tex;
  }
  if (T.kind === 'flat' || T.kind === 'slope') {
    const sx = T.x[1] - T.x[0], sy = T.y[1] - T.y[0];
    const slope = T.kind === 'slope' ? T.slope : 0;
    const geo = new THREE.PlaneGeometry(sx / Math.cos(slope), sy);
    const tex = checker();
    tex.repeat.set(sx / Math.cos(slope), sy);  // 0.5 m squares
    const mesh = new THREE.Mesh(geo, new THREE.MeshLambertMaterial({ map: tex }));
    // the plane's centre on the surface z = x tan(slope), tilted about y
    const cx = (T.x[0] + T.x[1]) / 2;
    mesh.position.set(cx, (T.y[0] + T.y[1]) / 2, cx * Math.tan(slope));
    mesh.rotation.y = -slope;
    scene.add(mesh);
  } else {
    const pos = [], col = [];
    const d = T.cell, nx = T.nx, ny = T.ny, h = (i, j) => T.h[j * nx + i];
    const push = (x, y, z) => { pos.push(x, y, z); const c = groundColor(z); col.push(c.r, c.g, c.b); };
    const quad = (a, b, c, e) => { push.apply(null, a); push.apply(null, b); push.apply(null, c); push.apply(null, a); push.apply(null, c); push.apply(null, e); };
    if (T.kind === 'steps') {  // one flat top per cell and walls between cells of different height
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          const x0 = (T.i0 + i) * d, y0 = (T.j0 + j) * d, z = h(i, j);
          quad([x0, y0, z], [x0 + d, y0, z], [x0 + d, y0 + d, z], [x0, y0 + d, z]);
          if (i + 1 < nx && h(i + 1, j) !== z) { const z1 = h(i + 1, j); quad([x0 + d, y0, z], [x0 + d, y0, z1], [x0 + d, y0 + d, z1], [x0 + d, y0 + d, z]); }
          if (j + 1 < ny && h(i, j + 1) !== z) { const z1 = h(i, j + 1); quad([x0, y0 + d, z], [x0 + d, y0 + d, z], [x0 + d, y0 + d, z1], [x0, y0 + d, z1]); }
        }
    } else {  // noise: two triangles per lattice cell, split as the simulator's heightfield (fx + fy <= 1)
      for (let j = 0; j + 1 < ny; j++)
        for (let i = 0; i + 1 < nx; i++) {
          const x0 = (T.i0 + i) * d, y0 = (T.j0 + j) * d;
          push(x0, y0, h(i, j)); push(x0 + d, y0, h(i + 1, j)); push(x0, y0 + d, h(i, j + 1));
          push(x0 + d, y0, h(i + 1, j)); push(x0 + d, y0 + d, h(i + 1, j + 1)); push(x0, y0 + d, h(i, j + 1));
        }
    }
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    geo.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
    geo.computeVertexNormals();
    scene.add(new THREE.Mesh(geo, new THREE.MeshLambertMaterial({ vertexColors: THREE.VertexColors, side: THREE.DoubleSide })));
  }

  // The robot: one group per body, its shapes at their body-frame poses. Orange torso and links (the browser test
  // looks for this hue), dark feet.
  const materials = {
    torso: new THREE.MeshLambertMaterial({ color: 0xe0701a }),
    link: new THREE.MeshLambertMaterial({ color: 0xf29a38 }),
    foot: new THREE.MeshLambertMaterial({ color: 0x303030 }),
  };
  const bodies = [];
  for (let i = 0; i < nb; i++) { const g = new THREE.Group(); scene.add(g); bodies.push(g); }
  for (const s of D.robot.shapes) {
    const mat = materials[s.part] || materials.link;
    const parts = [];
    if (s.type === 'box') parts.push([new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]), 0]);
    else if (s.type === 'sphere') parts.push([new THREE.SphereBufferGeometry(s.radius, 20, 14), 0]);
    else {
      // three.js cylinders run along y; ours along the shape's z
      const c = new THREE.CylinderBufferGeometry(s.radius, s.radius, s.length, 20);
      c.rotateX(Math.PI / 2);
      parts.push([c, 0]);
      if (s.type === 'capsule') {
        parts.push([new THREE.SphereBufferGeometry(s.radius, 16, 12), s.length / 2]);
        parts.push([new THREE.SphereBufferGeometry(s.radius, 16, 12), -s.length / 2]);
      }
    }
    const holder = new THREE.Group();
    holder.position.set(s.p[0], s.p[1], s.p[2]);
    holder.quaternion.set(s.q[0], s.q[1], s.q[2], s.q[3]);
    for (const [g, z] of parts) { const m = new THREE.Mesh(g, mat); m.position.z = z; holder.add(m); }
    bodies[s.b].add(holder);
  }

  // Ground reaction forces (arrows from the contact point), foot trails, the commanded speed.
  const mg = D.robot.mass_kg * 9.81, forceScale = 0.45 / mg;  // the robot's weight on one foot: 0.45 m
  const arrows = [], trails = [];
  const trailColors = [0x1f77b4, 0x17a2b8, 0x2c6fbb, 0x3aa0a0];
  const trailSamples = Math.max(2, Math.round(1.5 * A.fps));  // the last 1.5 s
  // An arrow with a visible shaft (a WebGL line is one pixel wide), drawn over everything: a stance force points
  // along the leg and would otherwise hide inside it.
  function Arrow(color, radius) {
    const mat = new THREE.MeshBasicMaterial({ color: color, depthTest: false, transparent: true, opacity: 0.9 });
    this.group = new THREE.Group();
    this.shaft = new THREE.Mesh(new THREE.CylinderBufferGeometry(radius, radius, 1, 10), mat);
    this.head = new THREE.Mesh(new THREE.ConeBufferGeometry(2.6 * radius, 1, 14), mat);
    this.group.add(this.shaft, this.head);
    this.group.renderOrder = this.shaft.renderOrder = this.head.renderOrder = 10;
    scene.add(this.group);
  }
  // from origin along dir (unit), len long; three.js cylinders and cones run along y
  Arrow.prototype.set = function (origin, dir, len) {
    const head = Math.min(0.3 * len, 0.07);
    this.group.position.copy(origin);
    this.group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir);
    this.shaft.scale.set(1, Math.max(1e-3, len - head), 1);
    this.shaft.position.y = (len - head) / 2;
    this.head.scale.set(1, head, 1);
    this.head.position.y = len - head / 2;
  };
  for (let f = 0; f < nf; f++) {
    arrows.push(new Arrow(0x7a3cc8, 0.009));
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * (trailSamples + 1)), 3));
    const l = new THREE.Line(g, new THREE.LineBasicMaterial({ color: trailColors[f % 4] }));
    l.frustumCulled = false;
    scene.add(l);
    trails.push(l);
  }
  const cmdArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.5, 0x2a9d3a, 0.08, 0.05);
  scene.add(cmdArrow);

  // ---------------------------------------------------------------------------------------------------------
  // Playback: the samples interpolated at the animation time (positions linearly, rotations by slerp).
  const t0 = A.t[0], t1 = A.t[A.n - 1];
  const play = { t: t0, playing: true, rate: 1 };
  if (url.has('t')) play.t = Math.min(t1, Math.max(t0, parseFloat(url.get('t')) || t0));
  if (url.has('rate')) play.rate = parseFloat(url.get('rate')) || 1;
  if (url.get('paused') === '1') play.playing = false;
  const loop = url.get('loop') !== '0';
  const qa = new THREE.Quaternion(), qb = new THREE.Quaternion(), va = new THREE.Vector3(), vb = new THREE.Vector3();
  const basePos = new THREE.Vector3(), lastBase = new THREE.Vector3();
  function sampleAt(t) {
    const f = Math.min(A.n - 1, Math.max(0, (t - t0) * A.fps));
    const k = Math.min(A.n - 2, Math.floor(f)), w = A.n > 1 ? f - k : 0;
    return [Math.max(0, k), w];
  }
  function poseBodies(t) {
    const [k, w] = sampleAt(t), k1 = Math.min(A.n - 1, k + 1);
    for (let i = 0; i < nb; i++) {
      const a = (k * nb + i) * 7, b = (k1 * nb + i) * 7, P = A.pose;
      va.set(P[a], P[a + 1], P[a + 2]); vb.set(P[b], P[b + 1], P[b + 2]);
      qa.set(P[a + 3], P[a + 4], P[a + 5], P[a + 6]); qb.set(P[b + 3], P[b + 4], P[b + 5], P[b + 6]);
      bodies[i].position.copy(va.lerp(vb, w));
      THREE.Quaternion.slerp(qa, qb, bodies[i].quaternion, w);
    }
    basePos.copy(bodies[0].position);
    // forces and trails at the nearest sample (a contact starts and ends between samples: not interpolated)
    const n = w < 0.5 ? k : k1, r = D.robot.foot_radius;
    const showF = document.getElementById('forces').checked, showT = document.getElementById('trails').checked;
    for (let f = 0; f < nf; f++) {
      const j = 3 * (n * nf + f), F = new THREE.Vector3(A.grf[j], A.grf[j + 1], A.grf[j + 2]);
      const on = A.contact[n * nf + f] && F.length() > 1 && showF;
      arrows[f].group.visible = !!on;
      if (on) {
        const len = F.length() * forceScale;
        arrows[f].set(new THREE.Vector3(A.foot[j], A.foot[j + 1], A.foot[j + 2] - r), F.normalize(), len);
      }
      trails[f].visible = showT;
      const attr = trails[f].geometry.attributes.position, first = Math.max(0, n - trailSamples);
      let m = 0;
      for (let s = first; s <= n; s++, m++) {
        const q = 3 * (s * nf + f);
        attr.setXYZ(m, A.foot[q], A.foot[q + 1], A.foot[q + 2] - r);
      }
      attr.needsUpdate = true;
      trails[f].geometry.setDrawRange(0, m);
    }
    // the command along the torso's heading, above it
    const yaw = new THREE.Euler().setFromQuaternion(bodies[0].quaternion, 'ZYX').z;
    const cmd = A.cmd[n];
    cmdArrow.visible = Math.abs(cmd) > 1e-3;
    cmdArrow.position.set(basePos.x, basePos.y, basePos.z + 0.25);
    cmdArrow.setDirection(new THREE.Vector3(Math.cos(yaw) * Math.sign(cmd), Math.sin(yaw) * Math.sign(cmd), 0));
    cmdArrow.setLength(Math.max(0.1, 0.25 * Math.abs(cmd)), 0.08, 0.05);
    return n;
  }

  // Camera: from the front left, looking at the torso; "follow" carries the camera along with the torso.
  // The distance scales with the robot: its reach is the farthest body origin or foot from the torso.
  // (measured on the first sample: the robot's size, whatever the moment shown)
  let reach = 0.3;
  const base0 = new THREE.Vector3(A.pose[0], A.pose[1], A.pose[2]);
  for (let i = 0; i < nb; i++)
    reach = Math.max(reach, base0.distanceTo(new THREE.Vector3(A.pose[7 * i], A.pose[7 * i + 1], A.pose[7 * i + 2])));
  for (let f = 0; f < nf; f++)
    reach = Math.max(reach, base0.distanceTo(new THREE.Vector3(A.foot[3 * f], A.foot[3 * f + 1], A.foot[3 * f + 2])));
  poseBodies(play.t);
  camera.position.set(basePos.x + 1.4 * reach, basePos.y - 3.2 * reach, basePos.z + 0.9 * reach);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(basePos);
  controls.update();
  lastBase.copy(basePos);

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    for (const p of plots) p.draw();
  }
  window.addEventListener('resize', resize);

  const playBtn = document.getElementById('play'), scrub = document.getElementById('scrub');
  const clock = document.getElementById('clock'), hud = document.getElementById('hud');
  scrub.min = t0; scrub.max = t1; scrub.step = 1 / A.fps;
  const setPlaying = (on) => { play.playing = on; playBtn.textContent = on ? 'pause' : 'play'; };
  setPlaying(play.playing);
  playBtn.addEventListener('click', () => setPlaying(!play.playing));
  scrub.addEventListener('input', () => { play.t = parseFloat(scrub.value); });
  document.getElementById('rate').value = String(play.rate);
  document.getElementById('rate').addEventListener('change', (e) => { play.rate = parseFloat(e.target.value); });
  window.addEventListener('keydown', function (e) {
    if (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
    if (e.code === 'Space') { setPlaying(!play.playing); e.preventDefault(); }
    if (e.code === 'ArrowRight') { setPlaying(false); play.t = Math.min(t1, play.t + 1 / A.fps); e.preventDefault(); }
    if (e.code === 'ArrowLeft') { setPlaying(false); play.t = Math.max(t0, play.t - 1 / A.fps); e.preventDefault(); }
  });
  for (const p of timePlots) p.onSeek = (t) => { play.t = Math.min(t1, Math.max(t0, t)); };

  // The test's read-back (probe=1): robot-coloured pixels (orange: hue 15..45 deg, saturated, not dark) of the
  // drawn frame, counted on a 16 x 12 grid over the canvas, and where the torso's origin is on the screen.
  const grid = { cols: 16, rows: 12 };
  let pixels = null;
  function readBack() {
    const gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    if (!pixels || pixels.length !== w * h * 4) pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const counts = new Array(grid.cols * grid.rows).fill(0);
    let total = 0;
    for (let y = 0; y < h; y += 2)
      for (let x = 0; x < w; x += 2) {
        const o = 4 * (y * w + x), r = pixels[o], g = pixels[o + 1], b = pixels[o + 2];
        const mx = Math.max(r, g, b), mn = Math.min(r, g, b);
        if (mx < 90 || mx - mn < 0.45 * mx || mx !== r) continue;
        const hue = 60 * (g - b) / (mx - mn);
        if (hue < 15 || hue > 45) continue;
        total++;
        // readPixels rows start at the bottom; the grid's rows from the top, as on the screen
        counts[Math.floor((h - 1 - y) * grid.rows / h) * grid.cols + Math.floor(x * grid.cols / w)]++;
      }
    const p = basePos.clone().project(camera);
    status.pixels = { width: w, height: h, step: 2, cols: grid.cols, rows: grid.rows, robot: total, grid: counts,
                      torso_screen: [(p.x + 1) / 2, (1 - p.y) / 2], time: play.t };
    if (!status.first_pixels) status.first_pixels = status.pixels;  // the first frame's, to compare with the last
  }

  let lastTs = null, lastPlotDraw = -1e9;
  // A hidden tab gets no frames: do not jump ahead by the time it was hidden.
  document.addEventListener('visibilitychange', () => { lastTs = null; });
  function frame(ts) {
    try {
      if (lastTs !== null && play.playing) {
        play.t += (ts - lastTs) / 1000 * play.rate;
        if (play.t > t1) {
          if (loop) play.t = t0 + (play.t - t1);
          else { play.t = t1; setPlaying(false); }
        }
      }
      lastTs = ts;
      const n = poseBodies(play.t);
      if (document.getElementById('follow').checked) {
        const d = basePos.clone().sub(lastBase);
        camera.position.add(d);
        controls.target.add(d);
      }
      lastBase.copy(basePos);
      controls.update();
      renderer.render(scene, camera);
      status.frames++;
      status.time = Math.round(play.t * 1e4) / 1e4;
      status.clock_ms = Math.round(ts);  // the frame's timestamp (virtual time in the test)
      if (probe) readBack();
      scrub.value = play.t;
      clock.textContent = 't = ' + play.t.toFixed(2) + ' / ' + t1.toFixed(2) + ' s';
      hud.textContent = 'commanded ' + fmt(A.cmd[n], 3) + ' m/s   actual v_x ' + fmt(A.vx[n], 3) + ' m/s\n' +
          'feet in contact: ' + D.robot.feet.filter((_, f) => A.contact[n * nf + f]).join(' ');
      if (ts - lastPlotDraw > 100) {  // the plots' time cursor at 10 Hz
        for (const p of timePlots) { p.cursor = play.t; p.draw(); }
        lastPlotDraw = ts;
      }
      writeStatus();
    } catch (e) {
      fail(e && e.stack ? e.stack : e);
      return;
    }
    requestAnimationFrame(frame);
  }
  try {
    resize();
    // report.html#cycle opens with that panel in view (ids: summary speed fig9 fig11 convergence params cycle)
    const target = location.hash && document.getElementById(location.hash.slice(1));
    if (target) right.scrollTop = target.offsetTop - right.offsetTop;
    status.ready = true;
    writeStatus();
    requestAnimationFrame(frame);
  } catch (e) {
    fail(e && e.stack ? e.stack : e);
  }
})();

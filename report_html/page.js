// The report page (docs/outputs.md "The report"): reads the JSON in #ukemi-data (written by
// report_html/page_data.cc) and builds the verdicts, metrics, timeline, plots (Chart.js) and the
// 3D replay (three.js), or a sweep's map (renderSweep). One time is shared by everything: the
// scrubber, the plots' cursors and the replays. `#selftest=...` in the URL runs checks for the
// browser tests (tests/report_html/) and writes their results into the element #ukemi-selftest.
/* global THREE, Chart */
'use strict';

(function() {
const data = JSON.parse(document.getElementById('ukemi-data').textContent);
const runs = data.runs;
const app = document.getElementById('app');
const state = {
  time: 0,
  end: 0,
  playing: false,
  zoom: null,
  listeners: []
};
const palette = [
  '#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22',
  '#17becf'
];
if (data.sweep) {
  renderSweep(data);
  return;
}
// Times and series come quantized (page_data.cc Quantized): {e, d}, value i = (d[0] + ... +
// d[i]) × 10^e, null: no value (NaN, a gap in the plot).
function decodeQuantized(q) {
  const out = new Array(q.d.length);
  const k = Math.pow(10, Math.abs(q.e));
  let sum = 0;
  for (let i = 0; i < q.d.length; ++i) {
    const d = q.d[i];
    if (d === null) {
      out[i] = NaN;
      continue;
    }
    sum += d;
    out[i] = q.e < 0 ? sum / k : sum * k;
  }
  return out;
}
for (const run of runs) {
  run.t = decodeQuantized(run.t);
  for (const s of run.series) s.y = decodeQuantized(s);
}

function el(tag, attrs, children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === 'text')
      e.textContent = v;
    else if (k === 'class')
      e.className = v;
    else
      e.setAttribute(k, v);
  }
  for (const c of children || [])
    e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
  return e;
}
function fmt(v, unit) {
  if (v === null || v === undefined) return '–';
  if (Array.isArray(v))
    return '[' + v.map((x) => fmt(x)).join(', ') + ']' + (unit ? ' ' + unit : '');
  if (typeof v === 'number')
    return (Number.isInteger(v) ? String(v) : v.toPrecision(4)) + (unit ? ' ' + unit : '');
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v === 'object') return JSON.stringify(v);
  return String(v);
}
function runName(run) {
  return run.summary.strategy || 'run';
}
// The index of the last sample at or before t.
function sampleAt(t, times) {
  let lo = 0, hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}
function phaseAt(run, sample) {
  let name = '';
  for (const [first, phase] of run.phases)
    if (first <= sample) name = phase;
  return name;
}

function setTime(t) {
  state.time = Math.min(Math.max(t, 0), state.end);
  for (const f of state.listeners) f(state.time);
}

// ---- Header, verdicts, metrics, landings, events.
const first = runs[0].summary;
app.appendChild(el('h1', {text: data.title}));
app.appendChild(el('p', {class: 'file'}, ['Scenario file: ', el('code', {text: first.file})]));

const verdicts = el('section', {id: 'verdicts'}, [el('h2', {text: 'Verdicts'})]);
const verdictRow = el('div', {class: 'side'});
runs.forEach((run, r) => {
  const s = run.summary;
  const box = el('div', {class: 'run'});
  box.appendChild(el('h3', {}, [
    runName(run) + ': ',
    el('span', {class: s.passed ? 'pass' : 'fail', text: s.passed ? 'passed' : 'failed'})
  ]));
  if (!s.complete) box.appendChild(el('p', {class: 'fail', text: 'incomplete run'}));
  const table = el('table', {class: 'verdicts', 'data-run': String(r)});
  table.appendChild(
      el('tr', {},
         ['Expectation', 'Verdict', 'Measured', 'Limit', 'Line'].map((h) => el('th', {text: h}))));
  run.expectations.forEach((e, i) => {
    const verdict = el('td', {class: e.passed ? 'pass' : 'fail'});
    if (!e.passed && e.time !== null) {
      const a = el('a', {
        href: '#',
        class: 'failed-link',
        'data-time': String(e.time),
        title: 'show t = ' + e.time + ' s',
        text: 'FAIL at ' + fmt(e.time, 's')
      });
      a.addEventListener('click', (ev) => {
        ev.preventDefault();
        setTime(e.time);
      });
      verdict.appendChild(a);
    } else {
      verdict.textContent = e.passed ? 'PASS' : 'FAIL';
    }
    const tr =
        el('tr', {
          class: 'expectation',
          'data-index': String(i),
          'data-passed': String(e.passed),
          'data-line': String(e.line)
        },
           [
             el('td', {class: 'text', text: e.text, title: e.detail}), verdict,
             el('td', {class: 'measured', text: fmt(e.measured, e.unit)}),
             el('td', {class: 'limit', text: fmt(e.limit, e.unit)}),
             el('td', {class: 'line', text: (e.file || s.file) + ':' + e.line})
           ]);
    table.appendChild(tr);
  });
  box.appendChild(table);
  verdictRow.appendChild(box);
});
verdicts.appendChild(verdictRow);
app.appendChild(verdicts);

// ---- The replay and the shared controls.
const replaySection = el('section', {id: 'replay'}, [el('h2', {text: 'Replay'})]);
const views = el('div', {class: 'side'});
replaySection.appendChild(views);
app.appendChild(replaySection);
const controls = el('div', {id: 'controls'});
const play = el('button', {id: 'play', text: 'Play'});
for (const run of runs) state.end = Math.max(state.end, run.t.length ? run.t[run.t.length - 1] : 0);
const period = runs[0].t.length > 1 ? runs[0].t[1] - runs[0].t[0] : 0.001;
const scrubber = el('input', {
  id: 'scrubber',
  type: 'range',
  min: '0',
  max: String(state.end),
  step: String(period),
  value: '0'
});
const timeLabel = el('span', {id: 'time', text: 't = 0.000 s'});
const resetZoom = el('button', {id: 'reset-zoom', text: 'Reset zoom'});
controls.append(play, scrubber, timeLabel, resetZoom);
document.body.appendChild(controls);
scrubber.addEventListener('input', () => setTime(parseFloat(scrubber.value)));
state.listeners.push((t) => {
  if (parseFloat(scrubber.value) !== t) scrubber.value = String(t);
  timeLabel.textContent = 't = ' + t.toFixed(3) + ' s';
});
let lastFrame = null;
function step(now) {
  if (!state.playing) return;
  if (lastFrame !== null) {
    const t = state.time + (now - lastFrame) / 1000;
    if (t >= state.end) {
      setTime(state.end);
      state.playing = false;
      play.textContent = 'Play';
    } else
      setTime(t);
  }
  lastFrame = now;
  if (state.playing) requestAnimationFrame(step);
}
play.addEventListener('click', () => {
  state.playing = !state.playing;
  play.textContent = state.playing ? 'Pause' : 'Play';
  lastFrame = null;
  if (state.playing) {
    if (state.time >= state.end) setTime(0);
    requestAnimationFrame(step);
  }
});

const replays = runs.map((run, r) => makeReplay(run, r, views));

function makeReplay(run, r, parent) {
  const box = el('div', {class: 'view'});
  const label = el('div', {class: 'phase', 'data-run': String(r)});
  const canvasHolder = el('div', {class: 'canvas'});
  box.append(el('h3', {text: runName(run)}), canvasHolder, label);
  parent.appendChild(box);
  const rp = run.replay;
  const nf = rp.frames.length;
  if (nf === 0 || rp.bodies.length === 0) {
    canvasHolder.textContent = 'This run recorded no sample: nothing to replay.';
    return {root: null, show: () => {}, useVideoCamera: () => false, silhouette: () => {}};
  }
  const frameTimes = rp.frames.map((s) => run.t[s]);
  // Decoded poses: per body, Float64Array of 7 per frame (m, unit quaternion).
  const poses = rp.bodies.map((b) => {
    const out = new Float64Array(7 * nf);
    const acc = [0, 0, 0, 0, 0, 0, 0];
    for (let f = 0; f < nf && 7 * f + 6 < b.pose.length; ++f)
      for (let k = 0; k < 7; ++k) {
        acc[k] += b.pose[7 * f + k];
        out[7 * f + k] = k < 3 ? acc[k] * 1e-4 : acc[k] / 32767;
      }
    return out;
  });
  const width =
      Math.max(320, Math.floor((Math.min(window.innerWidth, 1400) - 40) / runs.length) - 20);
  const height = Math.round(width * 0.62);
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(1);
  renderer.setSize(width, height);
  renderer.setClearColor(0xf4f6f8);
  canvasHolder.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 0.9));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, width / height, 0.02, 100);
  camera.up.set(0, 0, 1);
  const material = (c) => new THREE.MeshLambertMaterial(
      {color: new THREE.Color(c[0], c[1], c[2]), transparent: c[3] < 1, opacity: c[3]});
  for (const s of rp.surfaces) {
    let mesh = null;
    if (s.k === 'ground') {
      mesh = new THREE.Mesh(new THREE.PlaneGeometry(200, 200), material(s.c));
      mesh.position.z = s.h;
      const grid = new THREE.GridHelper(200, 400, 0x888888, 0xbbbbbb);
      grid.rotation.x = Math.PI / 2;
      grid.position.z = s.h + 0.001;
      grid.userData.surface = true;
      scene.add(grid);
    } else if (s.k === 'plane') {
      mesh = new THREE.Mesh(new THREE.PlaneGeometry(6, 6), material(s.c));
      mesh.position.set(s.p[0], s.p[1], s.p[2]);
      mesh.quaternion.setFromUnitVectors(
          new THREE.Vector3(0, 0, 1), new THREE.Vector3(s.n[0], s.n[1], s.n[2]).normalize());
    } else if (s.k === 'box') {
      mesh = new THREE.Mesh(new THREE.BoxGeometry(s.s[0], s.s[1], s.s[2]), material(s.c));
      mesh.position.set(s.p[0], s.p[1], s.p[2]);
      mesh.quaternion.set(s.q[0], s.q[1], s.q[2], s.q[3]);
    }
    if (mesh) {
      mesh.material.side = THREE.DoubleSide;
      mesh.userData.surface = true;
      mesh.name = 'surface:' + s.name;
      scene.add(mesh);
    }
  }
  const meshGeometries = rp.meshes.map((m) => {
    const g = new THREE.BufferGeometry();
    const v = new Float32Array(m.v.length);
    for (let i = 0; i < m.v.length; ++i) v[i] = m.lo[i % 3] + m.v[i] * m.step[i % 3];
    g.setAttribute('position', new THREE.BufferAttribute(v, 3));
    g.setIndex(m.i);
    g.computeVertexNormals();
    return g;
  });
  const groups = rp.bodies.map((b) => {
    const group = new THREE.Group();
    group.name = 'body:' + b.name;
    for (const v of b.visuals) {
      let geometry;
      if (v.k === 'box')
        geometry = new THREE.BoxGeometry(v.s[0], v.s[1], v.s[2]);
      else if (v.k === 'sphere')
        geometry = new THREE.SphereGeometry(v.s, 24, 12);
      else if (v.k === 'cylinder') {
        geometry = new THREE.CylinderGeometry(v.s[0], v.s[0], v.s[1], 24);
        geometry.rotateX(Math.PI / 2);  // three's cylinders run along y, URDF's along z.
      } else
        geometry = meshGeometries[v.m];
      const mesh = new THREE.Mesh(geometry, material(v.c));
      if (v.k === 'mesh') mesh.scale.set(v.s[0], v.s[1], v.s[2]);
      mesh.position.set(v.p[0], v.p[1], v.p[2]);
      mesh.quaternion.set(v.q[0], v.q[1], v.q[2], v.q[3]);
      group.add(mesh);
    }
    scene.add(group);
    return group;
  });
  const arrows = [];
  function arrow(i) {
    while (arrows.length <= i) {
      const a =
          new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, 0xd62728);
      scene.add(a);
      arrows.push(a);
    }
    return arrows[i];
  }
  const root = groups[0];
  // The camera starts as the scenario's video camera (a follow camera aimed at the middle of
  // the base's path, then left to the user's orbit), else 3.5 m from the robot's start.
  const p0 = poses[0];
  const c0 = run.camera;
  let target = new THREE.Vector3(p0[0], p0[1], Math.max(0.4, p0[2] * 0.6));
  if (c0 && c0.mode === 'follow') {
    // Aimed at the middle of the ground the base covers during the run.
    let lo = [p0[0], p0[1]], hi = [p0[0], p0[1]];
    for (let f = 0; f < nf; ++f)
      for (let k = 0; k < 2; ++k) {
        lo[k] = Math.min(lo[k], p0[7 * f + k]);
        hi[k] = Math.max(hi[k], p0[7 * f + k]);
      }
    target = new THREE.Vector3(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), c0.follow_z);
    const ce = Math.cos(c0.elevation);
    camera.position.set(
        target.x + c0.distance * ce * Math.cos(c0.azimuth),
        target.y + c0.distance * ce * Math.sin(c0.azimuth),
        target.z + c0.distance * Math.sin(c0.elevation));
  } else if (c0) {
    target = new THREE.Vector3(c0.target[0], c0.target[1], c0.target[2]);
    camera.position.set(c0.position[0], c0.position[1], c0.position[2]);
  } else {
    camera.position.set(target.x + 2.2, target.y - 2.6, target.z + 1.0);
  }
  if (c0) {
    camera.fov = c0.fov_y * 180 / Math.PI;
    camera.updateProjectionMatrix();
  }
  camera.lookAt(target);
  const orbit = new THREE.OrbitControls(camera, renderer.domElement);
  orbit.target.copy(target);
  orbit.update();
  function render() {
    renderer.render(scene, camera);
  }
  orbit.addEventListener('change', render);
  const dir = new THREE.Vector3(), origin = new THREE.Vector3();
  function show(t) {
    // Frame f0 at or before t, interpolated toward f0 + 1.
    const f0 = sampleAt(t, frameTimes);
    const f1 = Math.min(f0 + 1, nf - 1);
    const span = frameTimes[f1] - frameTimes[f0];
    const w = span > 0 ? Math.min(Math.max((t - frameTimes[f0]) / span, 0), 1) : 0;
    groups.forEach((g, b) => {
      const P = poses[b], i = 7 * f0, j = 7 * f1;
      g.position.set(
          P[i] + w * (P[j] - P[i]), P[i + 1] + w * (P[j + 1] - P[i + 1]),
          P[i + 2] + w * (P[j + 2] - P[i + 2]));
      const sign =
          P[i + 3] * P[j + 3] + P[i + 4] * P[j + 4] + P[i + 5] * P[j + 5] + P[i + 6] * P[j + 6] <
              0 ?
          -1 :
          1;
      g.quaternion.set(
          P[i + 3] + w * (sign * P[j + 3] - P[i + 3]), P[i + 4] + w * (sign * P[j + 4] - P[i + 4]),
          P[i + 5] + w * (sign * P[j + 5] - P[i + 5]), P[i + 6] + w * (sign * P[j + 6] - P[i + 6]));
      g.quaternion.normalize();
    });
    const c = rp.contacts[w < 0.5 ? f0 : f1] || [];
    let n = 0;
    for (let k = 0; k + 6 < c.length; k += 7, ++n) {
      const a = arrow(n);
      origin.set(c[k] / 1000, c[k + 1] / 1000, c[k + 2] / 1000);
      dir.set(c[k + 3], c[k + 4], c[k + 5]).normalize();
      const length = Math.min(1.0, Math.max(0.02, c[k + 6] / 1000));  // 1 m per 1000 N.
      a.position.copy(origin);
      a.setDirection(dir);
      a.setLength(length, Math.min(0.05, 0.3 * length), Math.min(0.03, 0.2 * length));
      a.visible = true;
    }
    for (let k = 0; k < arrows.length; ++k) arrows[k].visible = k < n && !noArrows;
    if (video) placeVideoCamera();
    const sample = sampleAt(t, run.t);
    label.textContent = 'phase: ' + (phaseAt(run, sample) || '–') + '   contacts: ' + n;
    label.setAttribute('data-phase', phaseAt(run, sample));
    render();
  }
  // The view of `--snapshot` (engine/render/camera_view.cc): the scenario's follow or fixed
  // camera, its field of view and image size.
  let video = null, noArrows = false;
  function placeVideoCamera() {
    const c = video;
    const target = c.mode === 'follow' ?
        new THREE.Vector3(root.position.x, root.position.y, c.follow_z) :
        new THREE.Vector3(c.target[0], c.target[1], c.target[2]);
    const ce = Math.cos(c.elevation);
    const eye = c.mode === 'follow' ?
        target.clone().add(
            new THREE
                .Vector3(ce * Math.cos(c.azimuth), ce * Math.sin(c.azimuth), Math.sin(c.elevation))
                .multiplyScalar(c.distance)) :
        new THREE.Vector3(c.position[0], c.position[1], c.position[2]);
    camera.position.copy(eye);
    camera.lookAt(target);
  }
  function useVideoCamera() {
    if (!run.camera) return false;
    video = run.camera;
    renderer.setSize(video.width, video.height);
    camera.aspect = video.width / video.height;
    camera.fov = video.fov_y * 180 / Math.PI;
    camera.near = 0.05;
    camera.far = 250;
    camera.updateProjectionMatrix();
    orbit.enabled = false;
    return true;
  }
  // The robot alone in one flat colour on white (the browser tests' silhouette).
  function silhouette() {
    const flat = new THREE.MeshBasicMaterial({color: 0xff00ff});
    scene.traverse((o) => {
      if (o.userData.surface) o.visible = false;
    });
    for (const g of groups) {
      g.traverse((o) => {
        if (o.isMesh) o.material = flat;
      });
    }
    noArrows = true;
    renderer.setClearColor(0xffffff);
  }
  state.listeners.push(show);
  return {root, camera, renderer, show, groups, useVideoCamera, silhouette};
}

// ---- Timeline: phases as bands, controller events as ticks.
const timeline =
    el('section', {id: 'timeline'}, [el('h2', {text: 'Phases and controller events'})]);
runs.forEach((run) => {
  const bar = el('div', {class: 'timeline'});
  const phaseColors = {};
  run.phases.forEach(([firstSample, phase], k) => {
    if (!(phase in phaseColors))
      phaseColors[phase] = palette[Object.keys(phaseColors).length % palette.length];
    const t0 = run.t[firstSample];
    const t1 = k + 1 < run.phases.length ? run.t[run.phases[k + 1][0]] : run.t[run.t.length - 1];
    const band =
        el('div', {class: 'band', title: phase + ' from ' + t0.toFixed(3) + ' s', text: phase});
    band.style.left = (100 * t0 / state.end) + '%';
    band.style.width = (100 * (t1 - t0) / state.end) + '%';
    band.style.background = phaseColors[phase];
    bar.appendChild(band);
  });
  for (const e of run.events) {
    const tick = el('div', {class: 'event', title: e.t.toFixed(3) + ' s: ' + e.what});
    tick.style.left = (100 * e.t / state.end) + '%';
    tick.addEventListener('click', () => setTime(e.t));
    bar.appendChild(tick);
  }
  const cursor = el('div', {class: 'cursor'});
  bar.appendChild(cursor);
  state.listeners.push((t) => {
    cursor.style.left = (100 * t / state.end) + '%';
  });
  bar.addEventListener('click', (ev) => {
    if (ev.target.classList.contains('event')) return;
    const rect = bar.getBoundingClientRect();
    setTime(state.end * (ev.clientX - rect.left) / rect.width);
  });
  timeline.append(el('h3', {text: runName(run)}), bar);
  const list = el('ul', {class: 'events'});
  for (const e of run.events) {
    const a = el('a', {href: '#', text: e.t.toFixed(3) + ' s'});
    a.addEventListener('click', (ev) => {
      ev.preventDefault();
      setTime(e.t);
    });
    list.appendChild(el('li', {}, [a, ' ' + e.what]));
  }
  timeline.appendChild(list);
});
app.appendChild(timeline);

// ---- Plots.
const plotSection = el('section', {id: 'plots'}, [
  el('h2', {text: 'Plots'}), el('p', {
    class: 'hint',
    text: 'Hover for values; click a legend entry to hide its series; ' +
        'drag across a plot or turn the mouse wheel to zoom in time (every plot follows); click ' +
        'to move the time.'
  })
]);
const grid = el('div', {class: 'plots'});
plotSection.appendChild(grid);
app.appendChild(plotSection);
const charts = [];
const plotIds = [];
for (const run of runs)
  for (const p of run.plots)
    if (!plotIds.includes(p.id)) plotIds.push(p.id);
const cursorPlugin = {
  id: 'ukemiCursor',
  afterDraw(chart) {
    const x = chart.scales.x, area = chart.chartArea, ctx = chart.ctx;
    ctx.save();
    if (chart.$drag) {
      ctx.fillStyle = 'rgba(31,119,180,0.15)';
      ctx.fillRect(
          Math.min(chart.$drag.x0, chart.$drag.x1), area.top,
          Math.abs(chart.$drag.x1 - chart.$drag.x0), area.bottom - area.top);
    }
    const px = x.getPixelForValue(state.time);
    if (px >= area.left && px <= area.right) {
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(px, area.top);
      ctx.lineTo(px, area.bottom);
      ctx.stroke();
    }
    ctx.restore();
  },
};
function applyZoom() {
  for (const c of charts) {
    c.options.scales.x.min = state.zoom ? state.zoom[0] : 0;
    c.options.scales.x.max = state.zoom ? state.zoom[1] : state.end;
    c.update('none');
  }
}
resetZoom.addEventListener('click', () => {
  state.zoom = null;
  applyZoom();
});
plotIds.forEach((id) => {
  const datasets = [];
  let title = id, unit = '';
  runs.forEach((run, r) => {
    const p = run.plots.find((x) => x.id === id);
    if (!p) return;
    title = p.title;
    unit = p.unit;
    p.series.forEach((si, k) => {
      const s = run.series[si];
      const points = new Array(s.y.length);
      for (let i = 0; i < s.y.length; ++i) points[i] = {x: run.t[i], y: s.y[i]};
      datasets.push({
        label: (runs.length > 1 ? runName(run) + ': ' : '') + s.name,
        data: points,
        borderColor: palette[(runs.length > 1 ? r : k) % palette.length],
        borderDash: runs.length > 1 && k > 0 ? [4 + 2 * k, 3] : [],
        borderWidth: 1.5,
        pointRadius: 0,
        fill: false
      });
    });
    for (const [k, l] of (p.limits || []).entries()) {
      if (r > 0) continue;
      datasets.push({
        label: 'limit ' + l.name,
        data: [{x: 0, y: l.y}, {x: state.end, y: l.y}],
        borderColor: '#999',
        borderDash: [2, 3],
        borderWidth: 1,
        pointRadius: 0,
        fill: false,
        order: 10 + k
      });
    }
  });
  const canvas = el('canvas');
  const holder = el('div', {class: 'plot', 'data-plot': id}, [canvas]);
  grid.appendChild(holder);
  const chart = new Chart(canvas.getContext('2d'), {
    type: 'line',
    data: {datasets},
    options: {
      animation: false,
      responsive: true,
      maintainAspectRatio: false,
      parsing: false,
      normalized: true,
      events: ['mousemove', 'mouseout', 'click'],
      interaction: {mode: 'nearest', axis: 'x', intersect: false},
      scales: {
        x: {type: 'linear', min: 0, max: state.end, title: {display: true, text: 't [s]'}},
        y: {title: {display: true, text: unit}}
      },
      plugins: {
        title: {display: true, text: title},
        legend: {position: 'bottom', labels: {boxWidth: 12}},
        decimation: {enabled: true, algorithm: 'min-max'},
        tooltip: {
          callbacks:
              {title: (items) => items.length ? 't = ' + items[0].parsed.x.toFixed(3) + ' s' : ''}
        },
      },
    },
    plugins: [cursorPlugin],
  });
  charts.push(chart);
  const valueAt = (clientX) => {
    const rect = canvas.getBoundingClientRect();
    return chart.scales.x.getValueForPixel(clientX - rect.left);
  };
  canvas.addEventListener('mousedown', (ev) => {
    const rect = canvas.getBoundingClientRect();
    chart.$drag = {x0: ev.clientX - rect.left, x1: ev.clientX - rect.left, t0: valueAt(ev.clientX)};
  });
  canvas.addEventListener('mousemove', (ev) => {
    if (!chart.$drag) return;
    chart.$drag.x1 = ev.clientX - canvas.getBoundingClientRect().left;
    chart.draw();
  });
  window.addEventListener('mouseup', (ev) => {
    const drag = chart.$drag;
    if (!drag) return;
    chart.$drag = null;
    const t1 = valueAt(ev.clientX);
    if (Math.abs(drag.x1 - drag.x0) > 4) {
      state.zoom = [Math.max(0, Math.min(drag.t0, t1)), Math.min(state.end, Math.max(drag.t0, t1))];
      applyZoom();
    } else if (ev.target === canvas) {
      setTime(t1);
    }
  });
  canvas.addEventListener('wheel', (ev) => {
    ev.preventDefault();
    const [lo, hi] = state.zoom || [0, state.end];
    const at = valueAt(ev.clientX);
    const f = ev.deltaY > 0 ? 1.25 : 0.8;
    const nlo = Math.max(0, at - (at - lo) * f), nhi = Math.min(state.end, at + (hi - at) * f);
    state.zoom = nhi - nlo >= state.end ? null : [nlo, nhi];
    applyZoom();
  }, {passive: false});
});
state.listeners.push(() => {
  for (const c of charts) c.draw();
});

// ---- Metrics and landings.
const metrics = el('section', {id: 'metrics'}, [el('h2', {text: 'Metrics'})]);
const mt = el('table', {class: 'metrics'});
mt.appendChild(el(
    'tr', {}, [el('th', {text: 'metric'})].concat(runs.map((r) => el('th', {text: runName(r)})))));
for (const [key, value] of Object.entries(first.metrics || {})) {
  if (key === 'landings' || (typeof value === 'object' && value !== null && !Array.isArray(value)))
    continue;
  mt.appendChild(el('tr', {'data-metric': key}, [
    el('td', {text: key})
  ].concat(runs.map((r) => el('td', {text: fmt((r.summary.metrics || {})[key])})))));
}
metrics.appendChild(mt);
app.appendChild(metrics);
const landings =
    el('section', {id: 'landings'}, [el('h2', {text: 'Landings (BIP: best impact point, MPIP)'})]);
runs.forEach((run) => {
  const list = (run.summary.metrics || {}).landings || [];
  if (!list.length) return;
  const keys = Object.keys(list[0]);
  const table = el('table', {class: 'landings'});
  table.appendChild(el('tr', {}, keys.map((k) => el('th', {text: k}))));
  for (const l of list)
    table.appendChild(el('tr', {}, keys.map((k) => el('td', {text: fmt(l[k])}))));
  landings.append(el('h3', {text: runName(run)}), table);
});
if (landings.children.length === 1)
  landings.appendChild(el('p', {text: 'The landing search aimed no limb.'}));
app.appendChild(landings);

window.ukemiReport = {
  setTime,
  state,
  replays,
  charts
};
setTime(0);

// ---- Self-test (tests/report_html/): #selftest=base:0.5,1,2;link:0.3;shot:1.2;zoom:1,1.5;toggle:0
// Steps run in order; zoom and toggle send mouse events to a plot's canvas.
const hash = decodeURIComponent(window.location.hash || '');
// A mouse event at the chart's pixel (x, y) (canvas coordinates) for its canvas.
function mouseEvent(chart, type, x, y, extra) {
  const rect = chart.canvas.getBoundingClientRect();
  const init = Object.assign(
      {clientX: rect.left + x, clientY: rect.top + y, bubbles: true, cancelable: true},
      extra || {});
  return type === 'wheel' ? new WheelEvent(type, init) : new MouseEvent(type, init);
}
// Dispatched on the canvas: page.js's own listeners (drag, wheel) run at once.
function mouseAt(chart, type, x, y, extra) {
  chart.canvas.dispatchEvent(mouseEvent(chart, type, x, y, extra));
}
// Handed to Chart.js as its canvas listener does a frame later (DomPlatform's throttled proxy
// calls chart._eventHandler with the event at canvas pixel (x, y)): headless chromium's virtual
// time runs too few animation frames to wait for it.
function chartEventAt(chart, type, x, y) {
  chart._eventHandler({type, chart, native: mouseEvent(chart, type, x, y), x, y});
}
if (hash.startsWith('#selftest='))
  (async () => {
    const results = {};
    try {
      await selfTestSteps(results);
    } catch (e) {
      console.error('self-test: ' + (e && e.stack ? e.stack : e));
    }
    results.charts = charts.length;
    results.errors = window.ukemiErrors || [];
    const out = el('pre', {id: 'ukemi-selftest'});
    out.textContent = JSON.stringify(results);
    document.body.appendChild(out);
  })();
async function selfTestSteps(results) {
  for (const part of hash.slice('#selftest='.length).split(';')) {
    const [name, arg] = part.split(':');
    if (name === 'zoom') {
      // zoom:T0,T1: drags across the first plot from T0 to T1, then turns the mouse wheel one
      // step back at the middle, then clicks Reset zoom; every plot's time range after each.
      const [t0, t1] = arg.split(',').map(parseFloat);
      const c = charts[0];
      const ranges = () => charts.map((k) => [k.scales.x.min, k.scales.x.max]);
      const y = (c.chartArea.top + c.chartArea.bottom) / 2;
      const x0 = c.scales.x.getPixelForValue(t0), x1 = c.scales.x.getPixelForValue(t1);
      const timeBefore = state.time;
      mouseAt(c, 'mousedown', x0, y);
      mouseAt(c, 'mousemove', x1, y);
      mouseAt(c, 'mouseup', x1, y);
      const drag = ranges();
      mouseAt(c, 'wheel', c.scales.x.getPixelForValue((t0 + t1) / 2), y, {deltaY: 100});
      const wheel = ranges();
      resetZoom.click();
      results.zoom = {
        pixel: (c.scales.x.max - c.scales.x.min) / (c.chartArea.right - c.chartArea.left),
        drag,
        wheel,
        reset: ranges(),
        end: state.end,
        timeBefore,
        timeAfter: state.time
      };
    } else if (name === 'toggle') {
      // toggle:P: clicks the first legend entry of plot P twice; whether its series is visible
      // before, after the first click and after the second.
      const c = charts[parseInt(arg, 10)];
      const box = c.legend.legendHitBoxes[0];
      const click = () =>
          chartEventAt(c, 'click', box.left + box.width / 2, box.top + box.height / 2);
      const before = c.isDatasetVisible(0);
      click();
      const hidden = !c.isDatasetVisible(0);
      click();
      results.toggle = {
        plot: c.canvas.parentElement.getAttribute('data-plot'),
        label: c.data.datasets[0].label,
        datasets: c.data.datasets.length,
        before,
        hidden,
        again: c.isDatasetVisible(0),
        othersVisible: c.data.datasets.every((d, i) => i === 0 || c.isDatasetVisible(i))
      };
    } else if (name === 'base') {
      results.base = arg.split(',').map(parseFloat).map((t) => {
        scrubber.value = String(t);
        scrubber.dispatchEvent(new Event('input'));
        return {
          t,
          scrubber: parseFloat(scrubber.value),
          runs: replays.map(
              (r) => r.root ? [r.root.position.x, r.root.position.y, r.root.position.z] : null)
        };
      });
    } else if (name === 'link') {
      // link:R.I: the link of expectation I of run R.
      const [r, i] = arg.split('.');
      const a = document.querySelector(
          'table.verdicts[data-run="' + r + '"] tr[data-index="' + i + '"] a.failed-link');
      if (a) {
        setTime(0);
        a.click();
        results.link = {
          time: parseFloat(a.getAttribute('data-time')),
          scrubber: parseFloat(scrubber.value)
        };
      } else {
        results.link = {error: 'expectation ' + arg + ' has no failed link'};
      }
    } else if (name === 'shot') {
      // shot:T[,video][,silhouette]: only the first replay at T, with the video's camera, the
      // robot alone.
      const [t, ...how] = arg.split(',');
      if (how.includes('video')) results.video = replays[0].useVideoCamera();
      if (how.includes('silhouette')) replays[0].silhouette();
      setTime(parseFloat(t));
      document.body.classList.add('shot');
      results.shot = {time: state.time};
    }
  }
}

// ---- A sweep's page (report_page.h SweepPageHtml): the map of its runs, each cell a link.
// Polar when a key is a push's direction (radians) and another is numeric: the direction is the
// angle (from +x toward +y, counter-clockwise), the other key the ring. Otherwise a grid.
function renderSweep(data) {
  const sw = data.sweep;
  app.appendChild(el('h1', {text: data.title}));
  app.appendChild(el('p', {
    text: sw.found.length + ' of ' + sw.runs + ' runs; cells: green every run passed, red one ' +
        'failed, grey not simulated; the number is the largest ' + sw.metric + '.'
  }));
  const dir = sw.keys.findIndex((k, i) => /direction$/.test(k) && sw.units[i] === 'rad');
  const numeric = (i) => sw.found.every((r) => typeof r.values[i] === 'number');
  const ring = sw.keys.findIndex((k, i) => i !== dir && numeric(i));
  const across = dir >= 0 && ring >= 0 ? dir : (sw.keys.length > 0 ? 0 : -1);
  const up = dir >= 0 && ring >= 0 ? ring : (sw.keys.length > 1 ? 1 : -1);
  // Cells: the runs sharing the two axes' values.
  const cells = new Map();
  for (const r of sw.found) {
    const key = (across >= 0 ? r.texts[across] : '') + '|' + (up >= 0 ? r.texts[up] : '');
    if (!cells.has(key)) {
      cells.set(key, {
        a: across >= 0 ? r.values[across] : 0,
        at: across >= 0 ? r.texts[across] : '',
        u: up >= 0 ? r.values[up] : 0,
        ut: up >= 0 ? r.texts[up] : '',
        runs: []
      });
    }
    cells.get(key).runs.push(r);
  }
  const verdict = (c) => c.runs.some((r) => r.link === '') ?
      'none' :
      (c.runs.every((r) => r.passed) ? 'passed' : 'failed');
  const colors = {passed: '#2e9d48', failed: '#d23c3c', none: '#a0a0a0'};
  const largest = (c) => {
    const v = c.runs.map((r) => r.metric).filter((x) => typeof x === 'number');
    return v.length ? Math.max(...v) : null;
  };
  const describe = (c) =>
      c.runs
          .map(
              (r) => 'run ' + r.index + ' (' + r.texts.join(', ') +
                  '): ' + (r.passed ? 'passed' : 'failed') + ', ' + sw.metric + ' ' + fmt(r.metric))
          .join('\n');
  const list = [...cells.values()];
  const holder = el('div', {id: 'sweep-map'});
  app.appendChild(holder);
  const NS = 'http://www.w3.org/2000/svg';
  const svg = (tag, attrs) => {
    const e = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    return e;
  };
  const link = (c, shape) => {
    const first = c.runs.find((r) => r.link !== '');
    const a = svg('a', first ? {href: first.link} : {});
    shape.setAttribute('class', 'cell');
    shape.setAttribute('data-passed', verdict(c));
    shape.setAttribute('data-runs', c.runs.map((r) => r.index).join(','));
    shape.setAttribute('data-link', first ? first.link : '');
    shape.setAttribute('fill', colors[verdict(c)]);
    shape.setAttribute('stroke', '#fff');
    const title = svg('title');
    title.textContent = describe(c);
    shape.appendChild(title);
    a.appendChild(shape);
    return a;
  };
  const W = 640, H = 640, cx = W / 2, cy = H / 2;
  const map = svg('svg', {width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, 'font-size': 12});
  holder.appendChild(map);
  if (dir >= 0 && ring >= 0) {
    map.setAttribute('data-map', 'polar');
    const rings = [...new Set(list.map((c) => c.u))].sort((x, y) => x - y);
    const dirs = [...new Set(list.map((c) => c.a))].sort((x, y) => x - y);
    let gap = 2 * Math.PI;
    for (let i = 0; i < dirs.length; ++i) {
      const next = i + 1 < dirs.length ? dirs[i + 1] : dirs[0] + 2 * Math.PI;
      if (dirs.length > 1) gap = Math.min(gap, next - dirs[i]);
    }
    const half = Math.min(gap, dirs.length > 1 ? gap : Math.PI / 3) / 2;
    const R0 = 50, R1 = 250, dr = (R1 - R0) / rings.length;
    const pt = (r, a) =>
        (cx + r * Math.cos(a)).toFixed(2) + ' ' + (cy - r * Math.sin(a)).toFixed(2);
    for (const c of list) {
      const i = rings.indexOf(c.u);
      const r0 = R0 + i * dr, r1 = r0 + dr, a0 = c.a - half, a1 = c.a + half;
      const large = a1 - a0 > Math.PI ? 1 : 0;
      const d = 'M ' + pt(r1, a0) + ' A ' + r1 + ' ' + r1 + ' 0 ' + large + ' 0 ' + pt(r1, a1) +
          ' L ' + pt(r0, a1) + ' A ' + r0 + ' ' + r0 + ' 0 ' + large + ' 1 ' + pt(r0, a0) + ' Z';
      map.appendChild(link(c, svg('path', {d})));
      const v = largest(c);
      if (v !== null) {
        const t = svg('text', {
          x: cx + (r0 + dr / 2) * Math.cos(c.a),
          y: cy - (r0 + dr / 2) * Math.sin(c.a) + 4,
          'text-anchor': 'middle',
          fill: '#fff',
          'pointer-events': 'none'
        });
        t.textContent = fmt(v);
        map.appendChild(t);
      }
    }
    for (const c of list) {
      if (rings.indexOf(c.u) !== rings.length - 1) continue;
      const t = svg('text', {
        x: cx + (R1 + 22) * Math.cos(c.a),
        y: cy - (R1 + 22) * Math.sin(c.a) + 4,
        'text-anchor': 'middle'
      });
      t.textContent = c.at;
      map.appendChild(t);
    }
    rings.forEach((u, i) => {
      map.appendChild(svg('circle', {cx, cy, r: R0 + (i + 1) * dr, fill: 'none', stroke: '#ccc'}));
    });
    const ringTexts = rings.map((u) => list.find((c) => c.u === u).ut);
    const caption = el('p', {class: 'hint'});
    caption.textContent = 'angle: ' + sw.keys[dir] + ' (0 = +x, counter-clockwise toward +y); ' +
        'rings, inside out: ' + sw.keys[ring] + ' = ' + ringTexts.join(', ');
    holder.appendChild(caption);
  } else {
    map.setAttribute('data-map', 'grid');
    const xs = [...new Set(list.map((c) => c.at))], ys = [...new Set(list.map((c) => c.ut))];
    const cw = Math.min(120, (W - 120) / Math.max(1, xs.length));
    const ch = Math.min(60, (H - 80) / Math.max(1, ys.length));
    for (const c of list) {
      const x = 100 + xs.indexOf(c.at) * cw, y = 20 + (ys.length - 1 - ys.indexOf(c.ut)) * ch;
      map.appendChild(link(c, svg('rect', {x, y, width: cw - 2, height: ch - 2})));
      const v = largest(c);
      const t =
          svg('text', {x: x + cw / 2, y: y + ch / 2 + 4, 'text-anchor': 'middle', fill: '#fff'});
      t.textContent = v === null ? '' : fmt(v);
      map.appendChild(t);
    }
    xs.forEach((x, i) => {
      const t = svg(
          'text', {x: 100 + (i + 0.5) * cw, y: 20 + ys.length * ch + 16, 'text-anchor': 'middle'});
      t.textContent = x;
      map.appendChild(t);
    });
    ys.forEach((y, i) => {
      const t = svg('text', {x: 94, y: 20 + (ys.length - 0.5 - i) * ch + 4, 'text-anchor': 'end'});
      t.textContent = y;
      map.appendChild(t);
    });
    const caption = el('p', {class: 'hint'});
    caption.textContent = 'across: ' + (sw.keys[across] || '–') + '; up: ' + (sw.keys[up] || '–');
    holder.appendChild(caption);
  }
  // Every run, with its link.
  const table = el('table', {class: 'sweep-runs'});
  table.appendChild(
      el('tr', {},
         ['run'].concat(sw.keys, ['verdict', sw.metric, 'page']).map((h) => el('th', {text: h}))));
  for (const r of sw.found) {
    const a = r.link ? el('a', {href: r.link, text: r.link}) : el('span', {text: 'not simulated'});
    table.appendChild(el(
        'tr', {'data-index': String(r.index)},
        [el('td', {text: String(r.index)})].concat(r.texts.map((t) => el('td', {text: t}))).concat([
          el('td', {class: r.passed ? 'pass' : 'fail', text: r.passed ? 'passed' : 'failed'}),
          el('td', {text: fmt(r.metric)}), el('td', {}, [a])
        ])));
  }
  app.appendChild(el('h2', {text: 'Runs'}));
  app.appendChild(table);
  if ((window.location.hash || '').startsWith('#selftest')) {
    const out = el('pre', {id: 'ukemi-selftest'});
    out.textContent = JSON.stringify({
      map: map.getAttribute('data-map'),
      cells: document.querySelectorAll('.cell').length,
      errors: window.ukemiErrors || []
    });
    document.body.appendChild(out);
  }
}
})();

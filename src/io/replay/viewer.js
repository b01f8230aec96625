// SPDX-License-Identifier: BSD-3-Clause
// The 3D replay of report.html (three.js r111, THREE global; OrbitControls from its examples).
// Reads the scene from the JSON block #mcdpr-replay-scene (io/replay.h gives its layout), builds
// the floor, furniture, keep-out outlines, waypoints and one robot per track, and draws the
// robot at the time of the slider. window.mcdprReplay is the page's handle for scripts and the
// browser tests: setTime goes through the slider's own input event, so a test that calls it
// moves the robot exactly as a user's drag does.
(function () {
  'use strict';
  var root = document.getElementById('mcdpr-replay');
  var sceneBlock = document.getElementById('mcdpr-replay-scene');
  if (!root || !sceneBlock) return;
  var api = (window.mcdprReplay = {ready: false, duration: 0, tracks: 0});
  var data = JSON.parse(sceneBlock.textContent);
  var palette = ['#1f6fb4', '#d2691e', '#2c9f3c', '#8e44ad', '#7f5539', '#c2185b'];
  THREE.Object3D.DefaultUp.set(0, 0, 1);  // F0: z up

  function message(text) {
    var p = document.createElement('p');
    p.className = 'bad';
    p.textContent = text;
    root.appendChild(p);
  }

  var renderer;
  try {
    renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  } catch (e) {
    message('The replay needs WebGL, which this browser does not offer.');
    console.error('mcdpr replay: no WebGL: ' + e);
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  var view = document.createElement('div');
  view.className = 'replay-view';
  root.appendChild(view);
  view.appendChild(renderer.domElement);

  var scene = new THREE.Scene();
  scene.background = new THREE.Color('#f4f5f7');
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 0.75));
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(-3, -4, 8);
  scene.add(sun);

  function material(color, opacity) {
    var m = new THREE.MeshLambertMaterial({color: color});
    if (opacity < 1) {
      m.transparent = true;
      m.opacity = opacity;
      m.depthWrite = false;
    }
    return m;
  }
  function lineMaterial(color, opacity) {
    return new THREE.LineBasicMaterial({color: color, transparent: opacity < 1, opacity: opacity});
  }
  function polyline(points, color, opacity, closed) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    var line = closed ? new THREE.LineLoop(g, lineMaterial(color, opacity))
                      : new THREE.Line(g, lineMaterial(color, opacity));
    return line;
  }
  function verticalCylinder(radius, height, mat) {
    var g = new THREE.CylinderBufferGeometry(radius, radius, height, 32);
    g.rotateX(Math.PI / 2);
    var m = new THREE.Mesh(g, mat);
    m.position.z = height / 2;
    return m;
  }

  // The floor area with a 0.5 m grid.
  var fmin = data.floor.min, fmax = data.floor.max;
  var fw = fmax[0] - fmin[0], fh = fmax[1] - fmin[1];
  var cx = (fmin[0] + fmax[0]) / 2, cy = (fmin[1] + fmax[1]) / 2;
  var floor = new THREE.Mesh(new THREE.PlaneBufferGeometry(fw, fh), material('#ffffff', 1));
  floor.position.set(cx, cy, -0.001);
  scene.add(floor);
  var grid = [];
  for (var gx = Math.ceil(fmin[0] / 0.5) * 0.5; gx <= fmax[0] + 1e-9; gx += 0.5) {
    grid.push(gx, fmin[1], 0, gx, fmax[1], 0);
  }
  for (var gy = Math.ceil(fmin[1] / 0.5) * 0.5; gy <= fmax[1] + 1e-9; gy += 0.5) {
    grid.push(fmin[0], gy, 0, fmax[0], gy, 0);
  }
  var gridGeometry = new THREE.BufferGeometry();
  gridGeometry.setAttribute('position', new THREE.Float32BufferAttribute(grid, 3));
  scene.add(new THREE.LineSegments(gridGeometry, lineMaterial('#c9ccd1', 1)));
  scene.add(polyline([fmin[0], fmin[1], 0, fmax[0], fmin[1], 0, fmax[0], fmax[1], 0,
                      fmin[0], fmax[1], 0], '#555b63', 1, true));

  // Tables: a 3 cm top at their height on four legs; obstacles: cylinders.
  var wood = material('#b8875a', 1), legs = material('#6d5037', 1);
  data.tables.forEach(function (t) {
    var top = new THREE.Mesh(new THREE.BoxBufferGeometry(t.size[0], t.size[1], 0.03), wood);
    top.position.set(t.center[0], t.center[1], t.height - 0.015);
    scene.add(top);
    [[-1, -1], [1, -1], [1, 1], [-1, 1]].forEach(function (s) {
      var leg = verticalCylinder(0.02, Math.max(t.height - 0.03, 0.001), legs);
      leg.position.x = t.center[0] + s[0] * (t.size[0] / 2 - 0.04);
      leg.position.y = t.center[1] + s[1] * (t.size[1] / 2 - 0.04);
      scene.add(leg);
    });
  });
  var stone = material('#7c8590', 1);
  data.obstacles.forEach(function (o) {
    var c = verticalCylinder(o.radius, o.height, stone);
    c.position.x = o.center[0];
    c.position.y = o.center[1];
    scene.add(c);
  });
  // Moving obstacles: linear between their path's points, held before and after (CenterAt).
  var movingMaterial = material('#c0392b', 0.85);
  var moving = (data.moving_obstacles || []).map(function (o) {
    var c = verticalCylinder(o.radius, o.height, movingMaterial);
    var holder = new THREE.Group();
    holder.add(c);
    scene.add(holder);
    var trace = [];
    for (var i = 0; i < o.path.length; i += 3) trace.push(o.path[i + 1], o.path[i + 2], 0.004);
    if (trace.length > 3) scene.add(polyline(trace, '#c0392b', 0.5, false));
    return {path: o.path, holder: holder};
  });
  function centerAt(path, s) {
    var n = path.length / 3;
    if (n === 0) return [0, 0];
    if (s <= path[0]) return [path[1], path[2]];
    if (s >= path[3 * (n - 1)]) return [path[3 * (n - 1) + 1], path[3 * (n - 1) + 2]];
    var k = 1;
    while (path[3 * k] < s) ++k;
    var a = 3 * (k - 1), b = 3 * k, w = (s - path[a]) / (path[b] - path[a]);
    return [path[a + 1] + w * (path[b + 1] - path[a + 1]), path[a + 2] + w * (path[b + 2] - path[a + 2])];
  }

  // The keep-out regions the bases' reference points must stay out of, faintly.
  data.keep_out.forEach(function (k) {
    var pts = [];
    for (var i = 0; i < k.outline.length; i += 2) pts.push(k.outline[i], k.outline[i + 1], 0.002);
    scene.add(polyline(pts, '#d33c3c', 0.45, true));
  });
  var waypointMaterial = material('#f2a900', 1);
  data.waypoints.forEach(function (w) {
    var s = new THREE.Mesh(new THREE.SphereBufferGeometry(0.05, 16, 12), waypointMaterial);
    s.position.set(w.position[0], w.position[1], w.position[2]);
    scene.add(s);
  });

  // A name drawn on a sprite, which faces the camera at every orbit.
  function label(text, color) {
    var c = document.createElement('canvas');
    c.width = 256;
    c.height = 64;
    var g = c.getContext('2d');
    g.font = 'bold 40px sans-serif';
    g.fillStyle = color;
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(text, 128, 32);
    var sprite = new THREE.Sprite(new THREE.SpriteMaterial({map: new THREE.CanvasTexture(c),
                                                            depthWrite: false}));
    sprite.scale.set(0.9, 0.225, 1);
    return sprite;
  }

  var p = data.bases.length;
  var tmin = data.tension.min, tmax = data.tension.max;
  var noTension = new THREE.Color('#9e9e9e');
  // Blue at tension_min to red at tension_max; grey where no feasible tension exists.
  function tensionColor(t, out) {
    if (t === null || !isFinite(t)) return out.copy(noTension);
    var s = Math.min(Math.max((t - tmin) / Math.max(tmax - tmin, 1e-9), 0), 1);
    return out.setHSL(0.66 * (1 - s), 0.9, 0.45);
  }

  // One robot (bases, masts, cables, platform) and its traces per track.
  var robots = data.tracks.map(function (track, k) {
    var color = palette[k % palette.length];
    var opacity = k === 0 ? 1 : 0.55;
    var n = track.t.length;
    var group = new THREE.Group();
    scene.add(group);
    var trace = [];
    for (var i = 0; i < n; ++i) {
      trace.push(track.platform[3 * i], track.platform[3 * i + 1], track.platform[3 * i + 2]);
    }
    group.add(polyline(trace, color, 0.8 * opacity, false));
    var bases = data.bases.map(function (b, j) {
      var path = [];
      for (var i = 0; i < n; ++i) {
        var o = 3 * (i * p + j);
        path.push(track.bases[o], track.bases[o + 1], 0.003);
      }
      group.add(polyline(path, color, 0.6 * opacity, false));
      var shape = new THREE.Shape();
      for (var c = 0; c < b.footprint.length; c += 2) {
        if (c === 0) shape.moveTo(b.footprint[0], b.footprint[1]);
        else shape.lineTo(b.footprint[c], b.footprint[c + 1]);
      }
      var body = new THREE.Group();
      var slab = new THREE.Mesh(
          new THREE.ExtrudeBufferGeometry(shape, {depth: 0.08, bevelEnabled: false}),
          material(color, opacity));
      slab.position.z = 0.03;
      body.add(slab);
      // The driving direction: a cone along the base frame's x axis.
      var reach = 0;
      for (var c2 = 0; c2 < b.footprint.length; c2 += 2) reach = Math.max(reach, b.footprint[c2]);
      var cone = new THREE.Mesh(new THREE.ConeBufferGeometry(0.04, 0.12, 16),
                                material('#263238', opacity));
      cone.rotation.z = -Math.PI / 2;
      cone.position.set(reach + 0.06, 0, 0.07);
      body.add(cone);
      var mast = verticalCylinder(0.015, b.exit_height, material('#455a64', opacity));
      body.add(mast);
      var exit = new THREE.Mesh(new THREE.SphereBufferGeometry(0.025, 12, 10),
                                material('#263238', opacity));
      exit.position.z = b.exit_height;
      body.add(exit);
      if (k === 0) {
        var name = label(b.name, '#263238');
        name.position.z = b.exit_height + 0.14;
        body.add(name);
      }
      group.add(body);
      var cableGeometry = new THREE.BufferGeometry();
      cableGeometry.setAttribute('position', new THREE.Float32BufferAttribute(6, 3));
      var cable = new THREE.Line(cableGeometry,
                                 new THREE.LineBasicMaterial({color: 0x888888, linewidth: 2}));
      cable.frustumCulled = false;
      group.add(cable);
      return {body: body, cable: cable, exitHeight: b.exit_height};
    });
    var platform = new THREE.Mesh(new THREE.SphereBufferGeometry(0.05, 20, 14),
                                  material(color, opacity));
    group.add(platform);
    return {track: track, group: group, bases: bases, platform: platform, color: color};
  });
  api.tracks = robots.length;
  robots.forEach(function (r) {
    var t = r.track.t;
    api.duration = Math.max(api.duration, t.length ? t[t.length - 1] : 0);
  });

  // The frame pair around time s of a track and the weight of the later one.
  function bracket(t, s) {
    var n = t.length;
    if (n === 0 || s <= t[0]) return [0, 0, 0];
    if (s >= t[n - 1]) return [n - 1, n - 1, 0];
    var lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      var mid = (lo + hi) >> 1;
      if (t[mid] <= s) lo = mid;
      else hi = mid;
    }
    return [lo, hi, (s - t[lo]) / (t[hi] - t[lo])];
  }
  function mix(a, b, w) {
    if (a === null || b === null) return w < 0.5 ? a : b;
    return a + (b - a) * w;
  }

  var scratch = new THREE.Color();
  function state(r, s) {
    var tr = r.track, f = bracket(tr.t, s), i = f[0], k = f[1], w = f[2];
    var out = {platform: [], bases: [], tensions: [], mu: mix(tr.mu[i], tr.mu[k], w)};
    for (var a = 0; a < 3; ++a) out.platform.push(mix(tr.platform[3 * i + a], tr.platform[3 * k + a], w));
    for (var j = 0; j < p; ++j) {
      var oi = 3 * (i * p + j), ok = 3 * (k * p + j);
      out.bases.push([mix(tr.bases[oi], tr.bases[ok], w), mix(tr.bases[oi + 1], tr.bases[ok + 1], w),
                      mix(tr.bases[oi + 2], tr.bases[ok + 2], w)]);
      out.tensions.push(mix(tr.tensions[i * p + j], tr.tensions[k * p + j], w));
    }
    return out;
  }
  function pose(r, s) {
    var x = state(r, s);
    r.platform.position.set(x.platform[0], x.platform[1], x.platform[2]);
    r.bases.forEach(function (b, j) {
      var q = x.bases[j];
      b.body.position.set(q[0], q[1], 0);
      b.body.rotation.z = q[2];
      var pos = b.cable.geometry.attributes.position;
      pos.setXYZ(0, q[0], q[1], b.exitHeight);
      pos.setXYZ(1, x.platform[0], x.platform[1], x.platform[2]);
      pos.needsUpdate = true;
      b.cable.material.color.copy(tensionColor(x.tensions[j], scratch));
    });
    return x;
  }

  // Controls: play/pause, the time slider, the speed, the clock; the readout of each track.
  var bar = document.createElement('div');
  bar.className = 'replay-controls';
  var play = document.createElement('button');
  play.type = 'button';
  play.id = 'replay-play';
  play.textContent = 'Play';
  var slider = document.createElement('input');
  slider.type = 'range';
  slider.id = 'replay-time';
  slider.min = '0';
  slider.max = String(Math.round(api.duration * 100));
  slider.step = '1';
  slider.value = '0';
  slider.setAttribute('aria-label', 'time');
  var speed = document.createElement('select');
  speed.id = 'replay-speed';
  speed.setAttribute('aria-label', 'speed');
  [0.25, 0.5, 1, 2, 4, 8].forEach(function (v) {
    var o = document.createElement('option');
    o.value = String(v);
    o.textContent = v + '\u00d7';
    if (v === 1) o.selected = true;
    speed.appendChild(o);
  });
  var clock = document.createElement('span');
  clock.id = 'replay-clock';
  bar.appendChild(play);
  bar.appendChild(slider);
  bar.appendChild(speed);
  bar.appendChild(clock);
  root.appendChild(bar);

  var readout = document.createElement('table');
  readout.id = 'replay-readout';
  var head = '<tr><th>shown</th><th>track</th><th>t (s)</th><th>\u03bc (N)</th>';
  data.bases.forEach(function (b, j) {
    head += '<th>T' + (j + 1) + ' (N)</th>';
  });
  readout.innerHTML = head + '</tr>';
  var cells = robots.map(function (r) {
    var row = readout.insertRow();
    var shown = document.createElement('input');
    shown.type = 'checkbox';
    shown.checked = true;
    shown.addEventListener('change', function () {
      r.group.visible = shown.checked;
    });
    row.insertCell().appendChild(shown);
    var name = row.insertCell();
    name.textContent = r.track.name;
    name.style.color = r.color;
    name.style.fontWeight = 'bold';
    var c = [];
    for (var j = 0; j < p + 2; ++j) {
      var cell = row.insertCell();
      cell.className = 'num';
      c.push(cell);
    }
    return c;
  });
  root.appendChild(readout);
  var legend = document.createElement('p');
  legend.className = 'replay-legend';
  legend.textContent = 'Cables coloured by tension: blue at ' + tmin + ' N to red at ' + tmax +
      ' N, grey where no feasible tension exists. Faint red outlines: the keep-out regions of ' +
      'the bases\u2019 reference points. Drag to orbit, scroll to zoom, right-drag to pan.';
  root.appendChild(legend);

  function fixed(v, d) {
    return v === null || !isFinite(v) ? '\u2013' : v.toFixed(d);
  }
  var time = 0;
  function show(s) {
    time = Math.min(Math.max(s, 0), api.duration);
    clock.textContent = 't = ' + time.toFixed(2) + ' s / ' + api.duration.toFixed(2) + ' s';
    moving.forEach(function (m) {
      var c = centerAt(m.path, time);
      m.holder.position.set(c[0], c[1], 0);
    });
    robots.forEach(function (r, k) {
      var x = pose(r, time);
      var end = r.track.t.length ? r.track.t[r.track.t.length - 1] : 0;
      cells[k][0].textContent = Math.min(time, end).toFixed(2);
      cells[k][1].textContent = fixed(x.mu, 3);
      for (var j = 0; j < p; ++j) cells[k][j + 2].textContent = fixed(x.tensions[j], 2);
    });
  }
  slider.addEventListener('input', function () {
    show(Number(slider.value) / 100);
  });

  var playing = false, last = 0;
  function setPlaying(on) {
    playing = on;
    play.textContent = on ? 'Pause' : 'Play';
  }
  play.addEventListener('click', function () {
    if (!playing && time >= api.duration) {
      slider.value = '0';
      show(0);
    }
    setPlaying(!playing);
  });

  var camera = new THREE.PerspectiveCamera(45, 16 / 9, 0.05, 100);
  var span = Math.max(fw, fh);
  camera.position.set(cx - 0.1 * span, cy - 0.95 * span, 0.72 * span);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.set(cx, cy + 0.05 * span, 0.2);
  controls.update();

  function resize() {
    var width = Math.max(view.clientWidth, 320);
    var height = Math.round(width * 9 / 16);
    renderer.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();

  // Where base j of a track is drawn at the shown time, in CSS pixels of the canvas.
  api.basePixels = function (k) {
    var rect = renderer.domElement.getBoundingClientRect();
    return robots[k].bases.map(function (b) {
      var v = new THREE.Vector3(b.body.position.x, b.body.position.y, 0.07).project(camera);
      return [(v.x + 1) / 2 * rect.width, (1 - v.y) / 2 * rect.height];
    });
  };
  api.setTime = function (s) {
    slider.value = String(Math.round(s * 100));
    slider.dispatchEvent(new Event('input'));
  };
  api.time = function () {
    return time;
  };
  api.canvas = renderer.domElement;

  // A page address ending in #t=12.5 opens at that time.
  var start = /(?:^#|&)t=([0-9.]+)/.exec(window.location.hash);
  if (start) api.setTime(Number(start[1]));
  else show(0);
  function frame(now) {
    if (playing) {
      time += Math.min((now - last) / 1000, 0.1) * Number(speed.value);
      if (time >= api.duration) {
        time = api.duration;
        setPlaying(false);
      }
      slider.value = String(Math.round(time * 100));
      show(time);
    }
    last = now;
    controls.update();
    renderer.render(scene, camera);
    api.ready = true;
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(function (now) {
    last = now;
    frame(now);
  });
})();

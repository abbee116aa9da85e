// The flypath path view: the page script of `flypath plot PATH -o view.html`.
//
// Everything it shows comes from the data flypath embedded (#flypath-data, #flypath-meshes):
// the cameras are the sampled ones, frame by frame (position, gaze, up, fov), exactly as
// `flypath sample` prints them; nothing here recomputes a camera. three.js r111 draws.
//
// State in the URL fragment, so a view can be linked: #frame=40 opens at frame 40,
// #frame=40&view=camera looks through the camera at that frame (the window filled by its
// view, a small frame label in a corner), #play starts playing, #fps=5 plays and reports the
// frames drawn per second over 5 s on the console (a benchmark).
(function () {
  'use strict';

  const data = JSON.parse(document.getElementById('flypath-data').textContent);
  const frames = data.frames;
  const last = frames.length - 1;

  // ---- small helpers ----
  const v3 = (a) => new THREE.Vector3(a[0], a[1], a[2]);
  // Colours are given in sRGB and drawn through the linear pipeline (gamma output on).
  const srgb = (hex) => new THREE.Color(hex).convertGammaToLinear(2.2);
  const linear = (rgb) => new THREE.Color(rgb[0], rgb[1], rgb[2]);
  const kGaze = '#d62728', kUp = '#1f5fbf', kControl = '#888888';
  const kCurrent = '#ffb000', kFlag = '#ff7f0e', kTarget = '#8c564b', kWaypoint = '#e377c2';
  const fmt = (x, digits) => Number(x).toFixed(digits);

  function message(text) {
    const m = document.getElementById('message');
    m.textContent = text;
    m.style.display = 'block';
  }

  // Viridis (matplotlib, CC0) through the same nine stops as flypath's plots.
  const kViridis = ['#440154', '#472d7b', '#3b528b', '#2c728e', '#21918c', '#28ae80', '#5ec962',
    '#addc30', '#fde725'].map((h) => new THREE.Color(h));
  function viridis(x) {
    if (!(x >= 0)) x = 0;
    if (x > 1) x = 1;
    const f = x * 8, i = Math.min(7, Math.floor(f));
    return kViridis[i].clone().lerp(kViridis[i + 1], f - i);  // sRGB
  }
  const speedLo = data.speedRange[0], speedHi = data.speedRange[1];
  const constantSpeed = !(speedHi - speedLo > 1e-9 * Math.max(1, speedHi));
  const speedFraction = (s) =>
    constantSpeed ? 0.5 : Math.min(1, Math.max(0, (s - speedLo) / (speedHi - speedLo)));

  // ---- renderer ----
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true });
  } catch (e) {
    message('This page needs WebGL, which this browser does not provide: ' + e.message);
    console.error('flypath-view: no WebGL: ' + e.message);
    return;
  }
  renderer.gammaOutput = true;
  renderer.gammaFactor = 2.2;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  document.getElementById('view').appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  const sceneData = data.scene;
  // The background of the renders where there is a scene (linear radiance shown as sRGB).
  const background = sceneData ? new THREE.Color(sceneData.background[0],
    sceneData.background[1], sceneData.background[2]) : srgb('#20232a');
  if (sceneData) background.convertLinearToSRGB();
  renderer.setClearColor(background);
  // Ticks, knots and labels in black on a light background, in light grey on a dark one.
  const darkBackground = 0.2126 * background.r + 0.7152 * background.g + 0.0722 * background.b < 0.35;
  const kInk = darkBackground ? '#e0e0e0' : '#111111';

  const worldUp = v3(data.worldUp).normalize();
  const bounds = new THREE.Box3(v3(data.viewBounds.lo), v3(data.viewBounds.hi));
  const centre = bounds.getCenter(new THREE.Vector3());
  const radius = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 1e-6);
  const glyph = data.glyphLength;
  const sceneRadius = Math.max(radius, sceneData ? sceneData.radius : 0);

  // ---- the scene's triangles, shaded by their materials' colours under a simple sun ----
  const overlays = new THREE.Group();  // everything but the scene: hidden in camera view
  scene.add(overlays);
  if (sceneData) {
    const bytes = (function decode(text) {
      const binary = atob(text.trim());
      const out = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; ++i) out[i] = binary.charCodeAt(i);
      return out.buffer;
    })(document.getElementById('flypath-meshes').textContent);
    for (const object of sceneData.objects) {
      if (object.triangles === 0) continue;
      const geometry = new THREE.BufferGeometry();
      // Positions are 16-bit fractions of the object's box: the mesh's scale and position
      // undo that.
      geometry.setAttribute('position', new THREE.BufferAttribute(
        new Uint16Array(bytes, object.positions.offset, 3 * object.vertices), 3, true));
      if (object.normals)
        geometry.setAttribute('normal', new THREE.BufferAttribute(
          new Int8Array(bytes, object.normals.offset, 3 * object.vertices), 3, true));
      const Index = object.indices.bits === 16 ? Uint16Array : Uint32Array;
      geometry.setIndex(new THREE.BufferAttribute(
        new Index(bytes, object.indices.offset, 3 * object.triangles), 1));
      if (!object.normals) geometry.computeVertexNormals();
      // The bounds in the quantized space are the unit box (three.js r111 would compute them
      // from the raw 16-bit values, and cull the object by those).
      geometry.boundingBox = new THREE.Box3(new THREE.Vector3(0, 0, 0), new THREE.Vector3(1, 1, 1));
      geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(0.5, 0.5, 0.5), Math.sqrt(3) / 2);
      const emissive = Math.max(...object.emission) > 0;
      let material;
      if (emissive) {
        // A lamp shows its light's colour, brightest channel at 1.
        const e = object.emission, m = Math.max(...e);
        material = new THREE.MeshBasicMaterial({ color: linear([e[0] / m, e[1] / m, e[2] / m]) });
      } else {
        material = new THREE.MeshLambertMaterial({ color: linear(object.color), side: THREE.DoubleSide });
      }
      const mesh = new THREE.Mesh(geometry, material);
      mesh.position.copy(v3(object.lo));
      mesh.scale.copy(v3(object.extent));
      mesh.name = object.name;
      scene.add(mesh);
    }
    const sun = new THREE.DirectionalLight(0xffffff, 0.85);
    const toSun = sceneData.sun ? v3(sceneData.sun).negate().normalize()
      : worldUp.clone().multiplyScalar(2).add(v3(data.frame.a)).add(v3(data.frame.b).negate()).normalize();
    sun.position.copy(toSun);
    scene.add(sun);
    const sky = new THREE.HemisphereLight(0xffffff, 0x555555, 0.45);
    sky.position.copy(worldUp);
    scene.add(sky);
  }

  // ---- the path: curve coloured by speed, control points, knots, ticks, glyphs ----
  const curve = data.curve;
  const curvePoints = [];
  for (let i = 0; i < curve.positions.length; i += 3)
    curvePoints.push(new THREE.Vector3(curve.positions[i], curve.positions[i + 1], curve.positions[i + 2]));
  const tubeRadius = 0.005 * radius;
  (function drawCurve() {
    // A tube along the sampled points themselves (a polyline, nothing re-splined), one ring of
    // vertices per sample in that sample's speed colour.
    class Polyline extends THREE.Curve {
      getPoint(u, target) {
        const f = u * (curvePoints.length - 1), i = Math.min(curvePoints.length - 2, Math.floor(f));
        return (target || new THREE.Vector3()).lerpVectors(curvePoints[i], curvePoints[i + 1], f - i);
      }
    }
    if (curvePoints.length < 2) return;
    const radial = 6;
    const tube = new THREE.TubeBufferGeometry(new Polyline(), curvePoints.length - 1, tubeRadius, radial, false);
    const colours = new Float32Array(tube.attributes.position.count * 3);
    for (let i = 0; i < curvePoints.length; ++i) {
      const c = viridis(speedFraction(curve.speeds[i])).convertGammaToLinear(2.2);
      for (let k = 0; k <= radial; ++k) c.toArray(colours, 3 * (i * (radial + 1) + k));
    }
    tube.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    overlays.add(new THREE.Mesh(tube, new THREE.MeshBasicMaterial({ vertexColors: THREE.VertexColors })));
    // Where the scene hides it, the curve still shows faintly.
    overlays.add(new THREE.Mesh(tube, new THREE.MeshBasicMaterial({ vertexColors: THREE.VertexColors,
      transparent: true, opacity: 0.28, depthFunc: THREE.GreaterDepth, depthWrite: false })));
  })();

  function lines(points, colour, options) {
    const geometry = new THREE.BufferGeometry().setFromPoints(points);
    const material = options && options.dashed
      ? new THREE.LineDashedMaterial({ color: srgb(colour), dashSize: options.dash, gapSize: options.dash })
      : new THREE.LineBasicMaterial({ color: srgb(colour) });
    const object = options && options.strip ? new THREE.Line(geometry, material)
      : new THREE.LineSegments(geometry, material);
    if (options && options.dashed) object.computeLineDistances();
    return object;
  }

  // Control points (sphere volume grows with the NURBS weight) and the dashed control polygon.
  const controlPoints = data.controlPoints.map(v3);
  if (controlPoints.length > 0) {
    overlays.add(lines(controlPoints, '#777777', { strip: true, dashed: true, dash: 0.25 * glyph }));
    const ball = new THREE.SphereBufferGeometry(1, 12, 8);
    const material = new THREE.MeshLambertMaterial({ color: srgb(kControl), emissive: srgb('#303030') });
    controlPoints.forEach((p, i) => {
      const w = data.weights ? data.weights[i] : 1;
      const m = new THREE.Mesh(ball, material);
      m.position.copy(p);
      m.scale.setScalar(0.09 * glyph * Math.cbrt(w));
      overlays.add(m);
    });
  }
  // Waypoints: the points the path was authored to pass through.
  if (data.waypoints && data.waypoints.length > 0) {
    const ring = new THREE.OctahedronBufferGeometry(1, 1);
    const material = new THREE.MeshBasicMaterial({ color: srgb(kWaypoint) });
    for (const w of data.waypoints) {
      const m = new THREE.Mesh(ring, material);
      m.position.copy(v3(w.position));
      m.scale.setScalar(0.11 * glyph);
      overlays.add(m);
    }
  }
  // Knots: where the polynomial pieces join, small black diamonds.
  if (data.knots.length > 0) {
    const diamond = new THREE.OctahedronBufferGeometry(1, 0);
    const material = new THREE.MeshBasicMaterial({ color: srgb(kInk) });
    for (const k of data.knots) {
      const m = new THREE.Mesh(diamond, material);
      m.position.copy(v3(k));
      m.scale.setScalar(0.06 * glyph);
      overlays.add(m);
    }
  }

  // Frame ticks across the curve (along each frame's right vector), numbered every tickEvery.
  const labels = [];
  (function drawTicks() {
    const points = [];
    for (let f = 0; f <= last; f += data.tickEvery) {
      const c = frames[f], p = v3(c.position);
      const right = v3(c.gaze).cross(v3(c.up)).normalize().multiplyScalar(0.18 * glyph);
      points.push(p.clone().sub(right), p.clone().add(right));
      labels.push({ position: p.clone().add(right), text: String(c.frame) });
    }
    overlays.add(lines(points, kInk));
  })();

  // Gaze arrows (red), up glyphs (blue) and camera frustums every gazeEvery frames, in the
  // scene's aspect and each frame's own field of view.
  function frustumPoints(c, d, aspect) {
    const p = v3(c.position), g = v3(c.gaze), u = v3(c.up);
    const r = g.clone().cross(u).normalize();
    const ty = Math.tan(0.5 * c.fov * Math.PI / 180), tx = ty * aspect;
    const at = (x, y) => p.clone().addScaledVector(g, d).addScaledVector(r, d * x * tx).addScaledVector(u, d * y * ty);
    const k = [at(-1, 1), at(1, 1), at(1, -1), at(-1, -1)];
    const pts = [];
    for (const q of k) pts.push(p, q);
    for (let i = 0; i < 4; ++i) pts.push(k[i], k[(i + 1) % 4]);
    // The up triangle on the top edge, as modelling programs draw cameras.
    const t0 = at(-0.35, 1.1), t1 = at(0.35, 1.1), t2 = at(0, 1.6);
    pts.push(t0, t1, t1, t2, t2, t0);
    return pts;
  }
  (function drawGlyphs() {
    const gaze = [], up = [], frustums = [];
    for (let f = 0; f <= last; f += data.gazeEvery) {
      const c = frames[f], p = v3(c.position);
      gaze.push(p, p.clone().addScaledVector(v3(c.gaze), glyph));
      up.push(p, p.clone().addScaledVector(v3(c.up), 0.6 * glyph));
      frustums.push(...frustumPoints(c, 0.8 * glyph, data.aspect));
    }
    overlays.add(lines(gaze, kGaze));
    overlays.add(lines(up, kUp));
    overlays.add(lines(frustums, '#555555'));
  })();
  // Frames where a fallback fired: small orange rings.
  (function drawFlags() {
    const flagged = data.flags.velocityFallback;
    if (flagged.length === 0) return;
    const ring = new THREE.TorusBufferGeometry(1, 0.12, 6, 20);
    const material = new THREE.MeshBasicMaterial({ color: srgb(kFlag) });
    for (const f of flagged) {
      const m = new THREE.Mesh(ring, material);
      m.position.copy(v3(frames[f].position));
      m.lookAt(m.position.clone().add(v3(frames[f].gaze)));
      m.scale.setScalar(0.12 * glyph);
      overlays.add(m);
    }
  })();
  // The fixed look-at point: a brown crosshair.
  function crosshair(p, size, colour) {
    const a = v3(data.frame.a).multiplyScalar(size), b = v3(data.frame.b).multiplyScalar(size);
    const u = worldUp.clone().multiplyScalar(size);
    return lines([p.clone().sub(a), p.clone().add(a), p.clone().sub(b), p.clone().add(b),
      p.clone().sub(u), p.clone().add(u)], colour);
  }
  if (data.lookAt) overlays.add(crosshair(v3(data.lookAt), 0.3 * glyph, kTarget));

  // The camera at the slider's frame: its frustum in amber, a ball at the eye, and the moving
  // look-at point when the path has one.
  const marker = new THREE.Group();
  overlays.add(marker);
  const markerFrustum = lines([], kCurrent);
  marker.add(markerFrustum);
  const markerBall = new THREE.Mesh(new THREE.SphereBufferGeometry(1, 16, 12),
    new THREE.MeshBasicMaterial({ color: srgb(kCurrent) }));
  markerBall.scale.setScalar(0.07 * glyph);
  marker.add(markerBall);
  const markerTarget = crosshair(new THREE.Vector3(), 0.25 * glyph, kCurrent);
  marker.add(markerTarget);

  // ---- cameras: the orbit view, and the path's own camera ----
  const orbitCamera = new THREE.PerspectiveCamera(40, 1, radius * 1e-3, 50 * sceneRadius + 10 * radius);
  orbitCamera.up.copy(worldUp);
  // From the front right and above, as the plot's perspective view.
  const eyeDirection = v3(data.frame.a).multiplyScalar(0.55).addScaledVector(v3(data.frame.b), -0.8)
    .addScaledVector(worldUp, 0.45).normalize();
  orbitCamera.position.copy(centre).addScaledVector(eyeDirection, 1.15 * radius / Math.sin(20 * Math.PI / 180));
  const controls = new THREE.OrbitControls(orbitCamera, renderer.domElement);
  controls.target.copy(centre);
  controls.screenSpacePanning = true;
  controls.update();
  controls.addEventListener('change', requestDraw);

  // The path's camera takes the sampled frame as it is: position, gaze, up and fov.
  const pathCamera = new THREE.PerspectiveCamera(50, 1, 1e-3 * radius, 50 * sceneRadius + 10 * radius);
  pathCamera.matrixAutoUpdate = false;
  function placePathCamera(c) {
    const g = v3(c.gaze), u = v3(c.up), r = g.clone().cross(u);
    // worldFromCamera: columns right, up, -gaze, position (camera space looks down -z).
    pathCamera.matrix.set(r.x, u.x, -g.x, c.position[0],
      r.y, u.y, -g.y, c.position[1],
      r.z, u.z, -g.z, c.position[2],
      0, 0, 0, 1);
    pathCamera.matrixWorld.copy(pathCamera.matrix);
    pathCamera.matrixWorldInverse.getInverse(pathCamera.matrixWorld);
    pathCamera.fov = c.fov;
    pathCamera.updateProjectionMatrix();
  }

  // ---- state ----
  const state = { frame: 0, cameraView: false, playing: false };
  const slider = document.getElementById('slider');
  const playButton = document.getElementById('play');
  const cameraToggle = document.getElementById('camera-view');
  const info = document.getElementById('info');
  const frameLabel = document.getElementById('frame-label');
  slider.max = String(last);

  function setFrame(f) {
    state.frame = Math.max(0, Math.min(last, Math.round(f)));
    const c = frames[state.frame];
    slider.value = String(state.frame);
    markerFrustum.geometry.dispose();
    markerFrustum.geometry = new THREE.BufferGeometry().setFromPoints(frustumPoints(c, glyph, data.aspect));
    markerBall.position.copy(v3(c.position));
    markerTarget.visible = !!c.target;
    if (c.target) markerTarget.position.copy(v3(c.target));
    info.textContent = 'frame ' + c.frame + ' / ' + frames[last].frame + '   ' + fmt(c.time, 3) +
      ' s   speed ' + fmt(c.speed, 3) + ' units/s   fov ' + fmt(c.fov, 2) + '\u00b0';
    frameLabel.textContent = 'frame ' + c.frame + '  ' + fmt(c.time, 2) + ' s';
    placePathCamera(c);
    requestDraw();
  }
  function setCameraView(on) {
    state.cameraView = on;
    cameraToggle.checked = on;
    document.body.classList.toggle('camera-view', on);
    overlays.visible = !on;
    controls.enabled = !on;
    requestDraw();
  }
  function setPlaying(on) {
    state.playing = on && last > 0;
    playButton.innerHTML = state.playing ? '&#10074;&#10074;' : '&#9654;';
    if (state.playing) {
      if (state.frame >= last) setFrame(0);
      playStart = performance.now() - state.frame / data.fps * 1000;
      requestDraw();
    } else {
      writeFragment();
    }
  }
  let playStart = 0;

  // The fragment: frame=N, view=camera, play, fps=SECONDS.
  function readFragment() {
    const params = new URLSearchParams(location.hash.replace(/^#/, ''));
    const f = parseInt(params.get('frame'), 10);
    setFrame(Number.isFinite(f) ? f : state.frame);
    setCameraView(params.get('view') === 'camera');
    return params;
  }
  function writeFragment() {
    const hash = '#frame=' + state.frame + (state.cameraView ? '&view=camera' : '');
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }

  slider.addEventListener('input', () => { setPlaying(false); setFrame(Number(slider.value)); writeFragment(); });
  playButton.addEventListener('click', () => setPlaying(!state.playing));
  cameraToggle.addEventListener('change', () => { setCameraView(cameraToggle.checked); writeFragment(); });
  frameLabel.addEventListener('click', () => { setCameraView(false); writeFragment(); });
  window.addEventListener('hashchange', readFragment);
  window.addEventListener('keydown', (e) => {
    if (e.target && e.target.tagName === 'INPUT' && e.target.type !== 'range' && e.target.type !== 'checkbox') return;
    if (e.key === ' ') setPlaying(!state.playing);
    else if (e.key === 'ArrowRight') { setPlaying(false); setFrame(state.frame + 1); writeFragment(); }
    else if (e.key === 'ArrowLeft') { setPlaying(false); setFrame(state.frame - 1); writeFragment(); }
    else if (e.key === 'Home') { setPlaying(false); setFrame(0); writeFragment(); }
    else if (e.key === 'End') { setPlaying(false); setFrame(last); writeFragment(); }
    else if (e.key === 'c' || e.key === 'C') { setCameraView(!state.cameraView); writeFragment(); }
    else if (e.key === 'Escape' && state.cameraView) { setCameraView(false); writeFragment(); }
    else return;
    e.preventDefault();
  });

  // ---- text: title, legend, tick labels ----
  (function writeTexts() {
    const title = document.getElementById('title');
    const files = document.createElement('div');
    files.className = 'files';
    files.textContent = data.pathFile + (data.sceneFile ? '  in  ' + data.sceneFile : '');
    const facts = document.createElement('div');
    facts.textContent = data.summary;
    title.append(files, facts);
    if (sceneData && sceneData.trianglesOut < sceneData.trianglesIn) {
      const s = document.createElement('div');
      s.textContent = 'scene decimated from ' + sceneData.trianglesIn.toLocaleString('en') + ' to ' +
        sceneData.trianglesOut.toLocaleString('en') + ' triangles';
      title.append(s);
    }
    const legend = document.getElementById('legend');
    const bar = document.createElement('div');
    bar.className = 'bar';
    const stops = [];
    for (let i = 0; i <= 8; ++i) stops.push('#' + viridis(i / 8).getHexString() + ' ' + (i * 12.5) + '%');
    bar.style.background = 'linear-gradient(to right, ' + stops.join(', ') + ')';
    const ends = document.createElement('div');
    ends.className = 'ends';
    ends.innerHTML = '<span></span><span></span>';
    ends.children[0].textContent = fmt(speedLo, 2);
    ends.children[1].textContent = fmt(speedHi, 2) + ' units/s';
    const head = document.createElement('div');
    head.textContent = 'speed';
    legend.append(head, bar, ends);
    const entries = [[kGaze, 'gaze'], [kUp, 'up'], ['#555555', 'frustums every ' + data.gazeEvery + ' frames'],
      [kCurrent, 'camera at the slider'], ['#888888', 'control points'], ['#e0e0e0', 'knots, ticks every ' + data.tickEvery + ' frames']];
    if (data.waypoints && data.waypoints.length > 0) entries.push([kWaypoint, 'waypoints']);
    if (data.lookAt || frames.some((c) => c.target)) entries.push([kTarget, 'look-at point']);
    if (data.flags.velocityFallback.length > 0) entries.push([kFlag, 'gaze from a limit (velocity vanishes)']);
    for (const [colour, text] of entries) {
      const row = document.createElement('div');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = colour;
      row.append(swatch, document.createTextNode(text));
      legend.append(row);
    }
    const help = document.createElement('div');
    help.style.marginTop = '4px';
    help.style.color = '#aaa';
    help.textContent = 'drag: orbit, right-drag: pan, wheel: zoom; space: play, \u2190 \u2192: step, C: camera';
    legend.append(help);
    const layer = document.getElementById('labels');
    for (const l of labels) {
      l.element = document.createElement('div');
      l.element.textContent = l.text;
      layer.append(l.element);
    }
    if (data.waypoints)
      for (const w of data.waypoints) {
        if (w.time === undefined || w.time === null) continue;
        const l = { position: v3(w.position), text: fmt(w.time, 2) + ' s', element: document.createElement('div') };
        l.element.textContent = l.text;
        l.element.style.color = kWaypoint;
        layer.append(l.element);
        labels.push(l);
      }
  })();

  function placeLabels(camera, width, height) {
    const q = new THREE.Vector3();
    for (const l of labels) {
      q.copy(l.position).project(camera);
      const visible = q.z > -1 && q.z < 1 && Math.abs(q.x) < 1.1 && Math.abs(q.y) < 1.1;
      l.element.style.display = visible ? 'block' : 'none';
      if (visible) {
        l.element.style.left = ((q.x + 1) / 2 * width).toFixed(1) + 'px';
        l.element.style.top = ((1 - q.y) / 2 * height).toFixed(1) + 'px';
      }
    }
  }

  // ---- drawing: on demand, and every animation frame while playing ----
  let drawPending = false, reported = '';
  let measure = null;  // {until, count, start} while measuring frames per second
  function requestDraw() {
    if (drawPending) return;
    drawPending = true;
    requestAnimationFrame(draw);
  }
  function draw(now) {
    drawPending = false;
    if (state.playing) {
      const f = Math.floor((now - playStart) / 1000 * data.fps);
      if (f > last) { playStart = now; setFrame(0); } else if (f !== state.frame) setFrame(f);
      requestDraw();
    }
    const width = window.innerWidth, height = window.innerHeight;
    const canvas = renderer.domElement;
    if (canvas.width !== Math.floor(width * renderer.getPixelRatio()) ||
        canvas.height !== Math.floor(height * renderer.getPixelRatio()))
      renderer.setSize(width, height, false);
    const camera = state.cameraView ? pathCamera : orbitCamera;
    // The window's aspect, the frame's vertical fov: the window shows exactly the camera's view.
    if (camera.aspect !== width / height) {
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
    }
    renderer.render(scene, camera);
    if (!state.cameraView) placeLabels(camera, width, height);
    if (measure) {
      measure.count += 1;
      if (now >= measure.until) {
        const seconds = (now - measure.start) / 1000;
        console.log('flypath-view fps: ' + measure.count + ' frames in ' + seconds.toFixed(2) + ' s = ' +
          (measure.count / seconds).toFixed(1) + ' frames per second at ' + width + 'x' + height);
        measure = null;
      } else requestDraw();
    }
    const drawn = width + 'x' + height + (state.cameraView ? ' camera' : ' orbit');
    if (drawn !== reported) {
      reported = drawn;
      // For tests and scripts, on the first draw and whenever the window or the view changes:
      // what was drawn, with the camera that drew it.
      const e = orbitCamera.position, t = controls.target;
      console.log('flypath-view ready ' + JSON.stringify({
        frame: state.frame, view: state.cameraView ? 'camera' : 'orbit', width: width, height: height,
        orbit: { eye: [e.x, e.y, e.z], target: [t.x, t.y, t.z], up: [worldUp.x, worldUp.y, worldUp.z],
          fov: orbitCamera.fov, near: orbitCamera.near, far: orbitCamera.far },
        overlays: visibleOverlays(),
      }));
    }
  }

  // The panels over the view, [left, top, right, bottom] in CSS pixels.
  function visibleOverlays() {
    return Array.from(document.querySelectorAll('.overlay')).filter((e) => {
      const style = getComputedStyle(e);
      return style.display !== 'none' && style.visibility !== 'hidden' && parseFloat(style.opacity) > 0;
    }).map((e) => {
      const r = e.getBoundingClientRect();
      return [r.left, r.top, r.right, r.bottom];
    });
  }

  window.addEventListener('resize', requestDraw);
  const params = readFragment();
  if (params.has('play') || params.has('fps')) setPlaying(true);
  if (params.has('fps')) {
    // Counted from a second after loading, once the window has its size.
    const seconds = Math.max(0.5, parseFloat(params.get('fps')) || 5);
    setTimeout(() => {
      const start = performance.now();
      measure = { start: start, until: start + seconds * 1000, count: 0 };
      requestDraw();
    }, 1000);
  }
  requestDraw();
})();

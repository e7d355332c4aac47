// The eigenhand viewer: draws an eigenhand-scene/1 document (embedded in the page as
// <script id="eigenhand-scene">) with three.js. One grasp is shown at a time: the hand's
// links at their poses, the object, and at each contact its point, normal, friction cone
// and force. Everything lives inside one closure; the page's only global is the test
// hook window.eigenhandViewer (docs/viewer.md).
(function () {
  "use strict";
  var STATUS_COLOURS = { stable: "stable", unbalanced: "unbalanced", slip: "slip" };
  // Unit suffixes of the numbers' keys (unbalanced_N -> "N"); keys without one are shown bare.
  var UNITS = { N: "N", Nm: "N m", m: "m", mm: "mm", rad: "rad", deg: "deg", s: "s", N_per_m: "N/m",
                Nm_per_rad: "N m/rad", J: "J", kg: "kg" };
  var hook = { ready: false, error: "" };
  var batch = true;  // nothing is drawn while the page sets up and while its self-check runs
  window.eigenhandViewer = hook;

  function $(id) { return document.getElementById(id); }
  function fail(message) {
    hook.error = message;
    $("error").textContent = message;
    throw new Error(message);
  }

  var scene;
  try {
    scene = JSON.parse($("eigenhand-scene").textContent);
  } catch (e) {
    fail("the embedded scene is not JSON: " + e.message);
  }
  if (scene.format !== "eigenhand-scene/1") fail("scene format " + scene.format + ", expected eigenhand-scene/1");

  // --- three.js setup --------------------------------------------------------------
  var container = $("view");
  var renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    fail("WebGL is not available in this browser: " + e.message);
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f2);
  container.appendChild(renderer.domElement);
  var world = new THREE.Scene();
  // The scene is in metres with z up (the base frame of the design).
  var camera = new THREE.PerspectiveCamera(40, 1, 1e-4, 100);
  camera.up.set(0, 0, 1);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.addEventListener("change", render);
  world.add(new THREE.HemisphereLight(0xffffff, 0x707070, 0.75));
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(1, -1.5, 2);
  world.add(sun);

  function mat4(a) { return new THREE.Matrix4().fromArray(a); }  // column-major, as the schema
  function vec3(a) { return new THREE.Vector3(a[0], a[1], a[2]); }

  function geometry(item) {
    var v = item.vertices, f = item.faces, pos = new Float32Array(f.length * 3);
    for (var i = 0; i < f.length; ++i) {
      pos[3 * i] = v[3 * f[i]]; pos[3 * i + 1] = v[3 * f[i] + 1]; pos[3 * i + 2] = v[3 * f[i] + 2];
    }
    var g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    g.computeVertexNormals();  // unindexed triangles: flat shading per face
    return g;
  }
  function placed(mesh) { mesh.matrixAutoUpdate = false; return mesh; }

  var linkMaterial = new THREE.MeshPhongMaterial({ color: 0x7f8fa6, flatShading: true, side: THREE.DoubleSide });
  var objectMaterial = new THREE.MeshPhongMaterial({ color: 0xe0a040, flatShading: true, side: THREE.DoubleSide,
                                                     transparent: true, opacity: 0.85 });
  var links = scene.links.map(function (l) {
    var m = placed(new THREE.Mesh(geometry(l), linkMaterial));
    m.name = "link " + l.name;
    world.add(m);
    return m;
  });
  var objects = scene.objects.map(function (o) {
    var m = placed(new THREE.Mesh(geometry(o), objectMaterial));
    m.name = "object " + o.name;
    m.visible = false;
    world.add(m);
    return m;
  });

  // Display lengths of normals and cones: a fraction of the hand's size at the first grasp.
  var size = 0.1;
  (function () {
    var box = new THREE.Box3();
    scene.grasps.length && scene.grasps[0].link_poses.forEach(function (p, i) {
      links[i].matrix.copy(mat4(p));
      links[i].updateMatrixWorld(true);
      box.expandByObject(links[i]);
    });
    if (!box.isEmpty()) size = Math.max(box.getSize(new THREE.Vector3()).length(), 1e-3);
  })();
  var normalLength = 0.15 * size, markerRadius = 0.012 * size;
  var forceScale = scene.force_scale_m_per_N > 0 ? scene.force_scale_m_per_N : 0.01;

  // --- per-grasp overlays: contacts, normals, cones, forces --------------------------
  var overlay = { contacts: new THREE.Group(), normals: new THREE.Group(), cones: new THREE.Group(),
                  forces: new THREE.Group() };
  Object.keys(overlay).forEach(function (k) { world.add(overlay[k]); });
  var markerGeometry = new THREE.SphereBufferGeometry(1, 12, 8);
  var markerMaterial = new THREE.MeshPhongMaterial({ color: 0xd02020 });
  var coneMaterial = new THREE.MeshBasicMaterial({ color: 0x3070d0, transparent: true, opacity: 0.25,
                                                   side: THREE.DoubleSide, depthWrite: false });

  function clear(group) { while (group.children.length) group.remove(group.children[0]); }

  // A fan of triangles from the contact point along the cone's edges, closed around.
  function coneMesh(c) {
    var apex = vec3(c.point), edges = c.cone, pos = [];
    for (var j = 0; j < edges.length; ++j) {
      var a = vec3(edges[j]).normalize().multiplyScalar(normalLength).add(apex);
      var b = vec3(edges[(j + 1) % edges.length]).normalize().multiplyScalar(normalLength).add(apex);
      pos.push(apex.x, apex.y, apex.z, a.x, a.y, a.z, b.x, b.y, b.z);
    }
    var g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(pos), 3));
    return new THREE.Mesh(g, coneMaterial);
  }

  function arrow(from, vector, length, colour) {
    var dir = vector.clone().normalize();
    return new THREE.ArrowHelper(dir, from, length, colour, 0.25 * length, 0.12 * length);
  }

  function drawContacts(g) {
    Object.keys(overlay).forEach(function (k) { clear(overlay[k]); });
    g.contacts.forEach(function (c) {
      var p = vec3(c.point);
      var marker = new THREE.Mesh(markerGeometry, markerMaterial);
      marker.position.copy(p);
      marker.scale.setScalar(markerRadius);
      overlay.contacts.add(marker);
      overlay.normals.add(arrow(p, vec3(c.normal), normalLength, 0x202020));
      if (c.cone && c.cone.length >= 3) overlay.cones.add(coneMesh(c));
      if (c.force) {
        var f = vec3(c.force), n = f.length();
        if (n > 0) overlay.forces.add(arrow(p, f, n * forceScale, 0xc01010));
      }
    });
  }

  // --- the side panel -----------------------------------------------------------------
  var current = -1, step = 0;
  var items = [];
  document.title = document.title || "eigenhand view";
  $("title").textContent = document.title;

  function statusClass(s) { return "status status-" + (STATUS_COLOURS[s] || "other"); }
  function formatNumber(v) {
    if (v === null || v === undefined) return "n/a";
    if (typeof v !== "number") return String(v);
    if (v === 0) return "0";
    var a = Math.abs(v);
    return a >= 1e-3 && a < 1e5 ? String(Number(v.toPrecision(4))) : v.toExponential(3);
  }
  function nameAndUnit(key) {
    for (var u in UNITS) {
      if (key.length > u.length + 1 && key.slice(-u.length - 1) === "_" + u)
        return [key.slice(0, -u.length - 1).replace(/_/g, " "), UNITS[u]];
    }
    return [key.replace(/_/g, " "), ""];
  }
  function row(table, name, value, unit) {
    var tr = table.insertRow();
    tr.insertCell().textContent = name;
    var td = tr.insertCell();
    td.className = "value";
    td.textContent = value + (unit ? " " + unit : "");
  }

  scene.grasps.forEach(function (g, i) {
    var li = document.createElement("li");
    var id = document.createElement("span");
    id.textContent = g.id;
    var st = document.createElement("span");
    st.className = statusClass(g.status);
    st.textContent = g.status;
    li.appendChild(id);
    li.appendChild(st);
    li.addEventListener("click", function () { select(i); });
    $("grasps").appendChild(li);
    items.push(li);
  });

  function showNumbers(g) {
    var t = $("numbers");
    while (t.rows.length) t.deleteRow(0);
    var o = g.object >= 0 ? scene.objects[g.object].name : "none";
    row(t, "object", o, "");
    row(t, "contacts", g.contacts.length, "");
    Object.keys(g.numbers || {}).forEach(function (k) {
      var nu = nameAndUnit(k);
      row(t, nu[0], formatNumber(g.numbers[k]), nu[1]);
    });
    if (g.wrench) {
      row(t, "object wrench force", g.wrench.force.map(formatNumber).join(", "), "N");
      row(t, "object wrench torque", g.wrench.torque.map(formatNumber).join(", "), "N m");
    }
  }

  function traceLength(g) { return g.trace ? g.trace.length : 0; }

  // Step k of the closing (0 .. trace length); the last position is the grasp itself, with its contacts.
  function pose(k) {
    var g = scene.grasps[current], n = traceLength(g);
    step = Math.max(0, Math.min(n, k));
    var poses = step < n ? g.trace[step].link_poses : g.link_poses;
    poses.forEach(function (p, i) { links[i].matrix.copy(mat4(p)); });
    var final = step === n;
    Object.keys(overlay).forEach(function (key) { overlay[key].visible = final && visibleOverlay(key); });
    $("trace").value = step;
    $("trace-label").textContent = final ? "the grasp (contacts shown)"
        : "step " + (step + 1) + " of " + n + ", actuation s = " + formatNumber(g.trace[step].t);
    render();
  }

  function visibleOverlay(key) {
    var box = { normals: "show-normals", cones: "show-cones", forces: "show-forces" }[key];
    return !box || $(box).checked;
  }

  function select(i) {
    if (!scene.grasps.length) return;
    current = Math.max(0, Math.min(scene.grasps.length - 1, i));
    var g = scene.grasps[current];
    items.forEach(function (li, k) { li.className = k === current ? "current" : ""; });
    items[current].scrollIntoView({ block: "nearest" });
    objects.forEach(function (m, k) { m.visible = k === g.object; });
    if (g.object >= 0) objects[g.object].matrix.copy(mat4(g.object_pose));
    $("grasp-title").textContent = "Grasp " + g.id + " (" + g.status + ")";
    showNumbers(g);
    drawContacts(g);
    var n = traceLength(g);
    $("trace-box").style.display = n ? "block" : "none";
    $("trace").max = n;
    pose(n);
  }

  // The camera looks at everything drawn, from beside the line from the hand to the object
  // (so that neither hides the contacts between them), a little from above.
  function frame() {
    var hand = new THREE.Box3(), all = new THREE.Box3();
    links.concat(objects).forEach(function (m) {
      if (!m.visible) return;
      m.updateMatrixWorld(true);
      all.expandByObject(m);
      if (links.indexOf(m) >= 0) hand.expandByObject(m);
    });
    if (all.isEmpty()) all.set(new THREE.Vector3(-0.05, -0.05, -0.05), new THREE.Vector3(0.05, 0.05, 0.05));
    var c = all.getCenter(new THREE.Vector3()), r = Math.max(all.getSize(new THREE.Vector3()).length(), 1e-3);
    var up = new THREE.Vector3(0, 0, 1), side = new THREE.Vector3(1, -1.5, 0).normalize();
    var g = scene.grasps[current];
    if (g && g.object >= 0 && !hand.isEmpty()) {
      var along = objects[g.object].getWorldPosition(new THREE.Vector3()).sub(hand.getCenter(new THREE.Vector3()));
      var across = along.clone().cross(up);
      if (across.length() > 1e-9 * r) side = across.normalize().add(along.normalize().multiplyScalar(0.3)).normalize();
    }
    controls.target.copy(c);
    camera.position.copy(c).addScaledVector(side, 1.5 * r).addScaledVector(up, 0.8 * r);
    camera.near = r / 200; camera.far = r * 50;
    camera.updateProjectionMatrix();
    controls.update();
  }

  function resize() {
    var w = Math.max(container.clientWidth, 1), h = Math.max(container.clientHeight, 1);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }

  function render() { if (!batch) renderer.render(world, camera); }

  ["show-normals", "show-cones", "show-forces"].forEach(function (id) {
    $(id).addEventListener("change", function () { pose(step); });
  });
  $("trace").addEventListener("input", function () { pose(Number($("trace").value)); });
  window.addEventListener("resize", resize);
  window.addEventListener("keydown", function (e) {
    var toggles = { n: "show-normals", c: "show-cones", f: "show-forces" };
    if (e.key === "ArrowDown") select(current + 1);
    else if (e.key === "ArrowUp") select(current - 1);
    else if (e.key === "ArrowRight") pose(step + 1);
    else if (e.key === "ArrowLeft") pose(step - 1);
    else if (e.key === "r") frame();
    else if (toggles[e.key]) { $(toggles[e.key]).checked = !$(toggles[e.key]).checked; pose(step); }
    else return;
    e.preventDefault();
  });

  // --- the test hook --------------------------------------------------------------------
  function visibleCount(group) { return group.visible ? group.children.length : 0; }
  hook.graspCount = function () { return scene.grasps.length; };
  hook.current = function () { return current; };
  hook.select = function (i) { select(i); return current; };
  hook.grasp = function (i) {
    var g = scene.grasps[i];
    return g ? { id: g.id, status: g.status, contacts: g.contacts.length, trace: traceLength(g) } : null;
  };
  // Meshes of the hand and the object drawn now (with at least one triangle); overlays are counted apart.
  hook.meshCount = function () {
    return links.concat(objects).filter(function (m) {
      return m.visible && m.geometry.attributes.position.count >= 3;
    }).length;
  };
  hook.contactCount = function () { return visibleCount(overlay.contacts); };
  hook.normalCount = function () { return visibleCount(overlay.normals); };
  hook.coneCount = function () { return visibleCount(overlay.cones); };
  hook.forceCount = function () { return visibleCount(overlay.forces); };
  hook.traceLength = function () { return current >= 0 ? traceLength(scene.grasps[current]) : 0; };
  hook.step = function (k) { if (k !== undefined) pose(k); return step; };
  hook.show = function (what, on) { $("show-" + what).checked = !!on; pose(step); };

  // With #eigenhand-test in the address, the page checks itself: every grasp's counts, the
  // toggles and the trace, written as JSON into <pre id="eigenhand-test"> (read by --dump-dom).
  function selfTest() {
    var out = { grasps: [] };
    for (var i = 0; i < hook.graspCount(); ++i) {
      hook.select(i);
      var r = { id: hook.grasp(i).id, status: hook.grasp(i).status, meshes: hook.meshCount(),
                contacts: hook.contactCount(), normals: hook.normalCount(), cones: hook.coneCount(),
                forces: hook.forceCount(), trace: hook.traceLength() };
      hook.show("cones", false); hook.show("forces", false);
      r.conesHidden = hook.coneCount(); r.forcesHidden = hook.forceCount();
      hook.show("cones", true); hook.show("forces", true);
      if (r.trace) { hook.step(0); r.contactsAtTraceStart = hook.contactCount(); hook.step(r.trace); }
      out.grasps.push(r);
    }
    hook.select(0);
    frame();
    out.ready = true;
    $("eigenhand-test").textContent = JSON.stringify(out);
  }

  resize();
  select(0);
  frame();
  if (window.location.hash === "#eigenhand-test") selfTest();
  batch = false;
  render();
  hook.ready = true;
})();

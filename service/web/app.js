// The shop's view: machine cards and the job table polled from the API every second, a program upload, and
// a 3D view of a job's tool path (three.js, served by the service itself). The token is taken once, from
// ?token= or the field, and kept for the tab (sessionStorage).
"use strict";

const state = { token: "", picked: null, path: null, scene: null };

function api(path, options = {}) {
  options.headers = Object.assign({ Authorization: "Bearer " + state.token }, options.headers || {});
  return fetch(path, options).then(async (r) => {
    const body = r.headers.get("content-type").startsWith("application/json") ? await r.json() : await r.text();
    if (!r.ok) throw new Error((body && body.error) || r.statusText);
    return body;
  });
}

function text(tag, content, cls) {
  const e = document.createElement(tag);
  e.textContent = content;
  if (cls) e.className = cls;
  return e;
}

// Progress and an ETA from the bytes sent over the last polls (the line's real pace, holds included).
const pace = {};
function eta(m) {
  if (!m.progress || m.progress >= 1 || (m.state !== "streaming" && m.state !== "held")) return "";
  const now = Date.now() / 1000, total = m.bytes_sent / m.progress;
  const p = pace[m.name] && pace[m.name].job === m.job ? pace[m.name] : (pace[m.name] = { job: m.job, t: now, bytes: m.bytes_sent });
  const rate = now > p.t + 2 ? (m.bytes_sent - p.bytes) / (now - p.t) : 0;
  const left = rate > 0 ? Math.round((total - m.bytes_sent) / rate) : null;
  return " " + Math.round(100 * m.progress) + " %" + (left === null ? "" : ", ETA " + Math.floor(left / 60) + ":" +
         String(left % 60).padStart(2, "0"));
}

function showMachines(machines) {
  const box = document.getElementById("machines");
  box.replaceChildren();
  const select = document.getElementById("upload-machine");
  const chosen = select.value;
  select.replaceChildren();
  for (const m of machines) {
    const card = document.createElement("div");
    card.className = "card";
    card.dataset.machine = m.name;
    card.append(text("h3", m.name));
    card.append(text("div", m.state + eta(m), "state state-" + m.state));
    const bar = document.createElement("div");
    bar.className = "bar";
    const fill = document.createElement("div");
    fill.style.width = Math.round(100 * (m.progress || 0)) + "%";
    bar.append(fill);
    card.append(bar);
    card.append(text("div", "job " + (m.job === null ? "-" : m.job) + ", " + m.blocks_sent + " blocks, " +
                     m.xoff_holds + " XOFF holds", "figures"));
    if (m.reason) card.append(text("div", m.reason, "reason"));
    box.append(card);
    const option = text("option", m.name);
    option.value = m.name;
    select.append(option);
  }
  if (chosen) select.value = chosen;
}

function showJobs(jobs) {
  const body = document.querySelector("#jobs tbody");
  body.replaceChildren();
  for (const j of jobs) {
    const row = document.createElement("tr");
    if (j.id === state.picked) row.className = "picked";
    for (const v of [j.id, j.machine, j.state, j.blocks_sent, j.bytes_sent, j.xoff_holds,
                     j.restart_line === null ? "" : j.restart_line, j.reason]) row.append(text("td", v));
    const actions = document.createElement("td");
    const view = text("button", "view");
    view.onclick = () => pick(j.id);
    actions.append(view);
    if (j.state === "interrupted") {
      const resume = text("button", "resume");
      resume.onclick = () => api("/api/jobs/" + j.id + "/resume", { method: "POST" }).then(refresh, report);
      actions.append(resume);
    }
    if (j.state === "queued" || j.state === "streaming" || j.state === "held") {
      const cancel = text("button", "cancel");
      cancel.onclick = () => api("/api/jobs/" + j.id + "/cancel", { method: "POST" }).then(refresh, report);
      actions.append(cancel);
    }
    row.append(actions);
    body.append(row);
  }
}

function report(error) { document.getElementById("status").textContent = error.message; }

function refresh() {
  if (!state.token) return Promise.resolve();
  return Promise.all([api("/api/machines"), api("/api/jobs")]).then(([machines, jobs]) => {
    document.getElementById("status").textContent = "";
    showMachines(machines);
    showJobs(jobs);
    const picked = jobs.find((j) => j.id === state.picked);
    if (picked && state.path) mark(markedLine(picked, machines));
  }, report);
}

// The 3D view: feed moves and rapids as two line sets, the block being executed as a red point.
function setupView() {
  const holder = document.getElementById("view");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setSize(holder.clientWidth, holder.clientHeight);
  renderer.setClearColor(0xffffff);
  holder.append(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(40, holder.clientWidth / holder.clientHeight, 0.1, 100000);
  state.scene = { renderer, camera, scene: new THREE.Scene(), marker: null };
}

function lines(points, color) {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(points, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color }));
}

function draw() { state.scene.renderer.render(state.scene.scene, state.scene.camera); }

// The dry run's error map of a job planned with it (fetched with the token, shown from a blob).
function showErrorMap(job) {
  const box = document.getElementById("errormap-box");
  box.hidden = !job || !job.errormap;
  if (box.hidden) return;
  document.getElementById("dryrun").textContent = job.dryrun || "";
  fetch("/api/jobs/" + job.id + "/errormap", { headers: { Authorization: "Bearer " + state.token } })
    .then((r) => (r.ok ? r.blob() : Promise.reject(new Error("error map: " + r.statusText))))
    .then((png) => {
      const img = document.getElementById("errormap");
      if (img.src) URL.revokeObjectURL(img.src);
      img.src = URL.createObjectURL(png);
    }, report);
}

function pick(id) {
  state.picked = id;
  document.getElementById("view-title").textContent = "tool path of job " + id;
  api("/api/jobs/" + id).then(showErrorMap, report);
  api("/api/jobs/" + id + "/path").then((path) => {
    state.path = path;
    const s = state.scene;
    s.scene = new THREE.Scene();
    const feed = [], rapid = [];
    for (let i = 1; i < path.lines.length; ++i) {
      const target = path.rapid[i] ? rapid : feed;
      target.push(path.points[3 * i - 3], path.points[3 * i - 2], path.points[3 * i - 1],
                  path.points[3 * i], path.points[3 * i + 1], path.points[3 * i + 2]);
    }
    s.scene.add(lines(feed, 0x1565c0));
    s.scene.add(lines(rapid, 0xef6c00));
    const box = new THREE.Box3().setFromArray(path.points);
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    s.camera.position.set(centre.x + 0.6 * size, centre.y - 0.9 * size, centre.z + 0.8 * size);
    s.camera.up.set(0, 0, 1);
    s.camera.lookAt(centre);
    s.marker = new THREE.Mesh(new THREE.SphereGeometry(size / 80, 12, 8), new THREE.MeshBasicMaterial({ color: 0xc62828 }));
    s.scene.add(s.marker);
    mark(0);
    refresh();
  }, report);
}

// The program line to mark for a job: while it streams, the block its control is executing (the service's
// estimate: at least this far, a reload buffer behind the line); an interrupted job's restart line; the
// end of a completed one.
function markedLine(job, machines) {
  const m = machines.find((x) => x.job === job.id && x.executing_line !== null);
  if (m) return m.executing_line;
  if (job.restart_line !== null) return job.restart_line;
  return job.state === "completed" ? Infinity : 0;
}

// Marks the last point of the path at or before program line `line`.
function mark(line) {
  const path = state.path;
  if (!path || !path.lines.length) return;
  let i = 0;
  while (i + 1 < path.lines.length && path.lines[i + 1] <= line) ++i;
  state.marker_line = path.lines[i];
  state.scene.marker.position.set(path.points[3 * i], path.points[3 * i + 1], path.points[3 * i + 2]);
  draw();
}

function useToken(token) {
  state.token = token;
  sessionStorage.setItem("spiraldnc-token", token);
  refresh();
}

window.addEventListener("DOMContentLoaded", () => {
  setupView();
  const fromUrl = new URLSearchParams(location.search).get("token");
  if (fromUrl) history.replaceState(null, "", location.pathname);  // not left in the address bar
  const token = fromUrl || sessionStorage.getItem("spiraldnc-token") || "";
  document.getElementById("token-form").onsubmit = (e) => {
    e.preventDefault();
    useToken(document.getElementById("token").value);
  };
  document.getElementById("upload").onsubmit = (e) => {
    e.preventDefault();
    const file = document.getElementById("upload-file").files[0];
    const machine = document.getElementById("upload-machine").value;
    if (!file || !machine) return;
    file.text().then((program) => api("/api/machines/" + encodeURIComponent(machine) + "/jobs",
                                      { method: "POST", body: program }))
      .then((r) => { document.getElementById("upload-result").textContent = "job " + r.id; refresh(); },
            (err) => { document.getElementById("upload-result").textContent = err.message; });
  };
  if (token) useToken(token);
  setInterval(refresh, 1000);
});

// lingua-bt live viewer: a thin client over /api (see docs/web-api.md).
//
// Every view is drawn from one snapshot (the JSON of /api/state). Live snapshots arrive by
// server-sent events; the timeline slider fetches past ones from /api/timeline/{tick}.
// A snapshot carries only the transcript lines added since the one before: the page keeps the
// whole transcript itself and asks /api/transcript for any lines it missed.
// User and robot text only ever reaches the DOM through textContent / SVG text nodes, never
// as HTML source, so nothing typed can become markup.

const SVG = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);

const view = {
  live: true,          // following the robot, or looking at the past
  latest: null,        // newest live snapshot
  shown: null,         // snapshot on screen
  ticks: [],           // ticks kept in the server's timeline (slider positions)
  capacity: 500,       // how many the server keeps (from /api/timeline)
  collapsed: new Set(),// node ids folded by the user
  expanded: new Set(), // node ids unfolded by the user (finished work folds by itself)
  seen: new Set(),     // node ids drawn before (new ones fade in)
  lastTranscript: -1,
  lines: [],           // the transcript so far (append-only, as on the server)
  fetching: false,     // a catch-up request to /api/transcript is under way
  drawPending: false,  // a redraw is scheduled
};

function el(tag, attrs = {}, text) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text !== undefined) node.textContent = text;
  return node;
}
function sv(tag, attrs = {}, text) {
  const node = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  if (text !== undefined) node.textContent = text;
  return node;
}

// ---- header ------------------------------------------------------------------------------
function drawHeader(s) {
  $("domain").textContent = s.domain;
  $("tick").textContent = s.tick;
  $("simtime").textContent = `${s.time_s.toFixed(1)} s`;
  const busy = $("busy");
  busy.textContent = s.busy ? "working" : (s.pending ? "thinking" : "idle");
  busy.classList.toggle("busy", s.busy || s.pending > 0);
}

// ---- dialogue ----------------------------------------------------------------------------
function drawTranscript(lines, force) {
  const list = $("transcript");
  if (!force && lines.length === view.lastTranscript) return;
  const pinned = list.scrollTop + list.clientHeight >= list.scrollHeight - 30;
  list.replaceChildren(...lines.map((line) => {
    const cls = line.speaker === "H" ? "H" : line.speaker === "R" ? "R" : "note";
    return el("li", { class: cls }, line.text);
  }));
  view.lastTranscript = lines.length;
  if (pinned || force) list.scrollTop = list.scrollHeight;
}

// The new lines a snapshot carries; a gap (a missed event, a fresh page) is filled from the API.
function takeTranscript(t) {
  const have = view.lines.length;
  if (t.from <= have && t.from + t.lines.length > have) {
    view.lines.push(...t.lines.slice(have - t.from));
  }
  if (view.lines.length < t.total) catchUp();
}

async function catchUp() {
  if (view.fetching) return;
  view.fetching = true;
  try {
    for (;;) {
      const r = await fetch(`/api/transcript?since=${view.lines.length}`);
      if (!r.ok) break;
      const page = await r.json();
      view.lines.push(...page.lines);
      if (!page.lines.length || view.lines.length >= page.total) break;
    }
  } finally {
    view.fetching = false;
  }
  if (view.shown) drawTranscript(view.lines.slice(0, view.shown.transcript.total), false);
}

function chatError(message) {
  const list = $("transcript");
  list.append(el("li", { class: "error" }, message));
  list.scrollTop = list.scrollHeight;
  view.lastTranscript = -1; // redraw from the server's transcript next time
}

async function post(path, text) {
  const response = await fetch(path, {
    method: "POST", headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ text }),
  });
  if (!response.ok) {
    let message = `${response.status} ${response.statusText}`;
    try { message = (await response.json()).error.message; } catch (_) { /* keep status */ }
    throw new Error(message);
  }
  return response.json();
}

$("chat").addEventListener("submit", async (event) => {
  event.preventDefault();
  const input = $("say");
  const text = input.value.trim();
  if (!text) return;
  input.value = "";
  try {
    await post(text.startsWith("@") ? "/api/directive" : "/api/say", text);
    if (!view.live) goLive();
  } catch (err) {
    chatError(err.message);
  }
});

// ---- behaviour tree ----------------------------------------------------------------------
const CHAR_W = 7.3, NODE_H = 26, ROW_H = 36, GAP_X = 26, PAD = 14;
const BADGE = { sequence: "→", selector: "?", parallel: "⇉", composite: "◆", decorator: "◇",
                subtree: "⤷", root: "", leaf: "" };
const CONDITIONS = new Set(["Holds", "Check"]);

function label(node) {
  if (node.type === "subtree") {
    const m = /^Subtree\((.*)\)$/.exec(node.name);
    if (m) {
      const parts = [...m[1].matchAll(/"((?:[^"\\]|\\.)*)"/g)].map((p) => p[1]);
      if (parts.length) return `${parts[0]}(${parts.slice(1).join(", ")})`;
    }
  }
  return node.name;
}

// Tidy layout: depth grows to the right, leaves take successive rows, a parent sits level with
// its first child. Widths come from the label length (monospace), so no text measuring.
function layout(root) {
  const boxes = [];
  let row = 0;
  const place = (node, x, depth, parent) => {
    const text = label(node);
    const badge = BADGE[node.type] || "";
    const w = Math.max(40, (text.length + (badge ? 2 : 0)) * CHAR_W + 22);
    const folded = node.children.length > 0 && isFolded(node);
    const box = { node, text, badge, x, w, depth, parent, folded, y: 0 };
    boxes.push(box);
    const kids = folded ? [] : node.children;
    if (!kids.length) {
      box.y = row++ * ROW_H;
    } else {
      const childBoxes = kids.map((c) => place(c, x + w + GAP_X, depth + 1, box));
      box.y = childBoxes[0].y;
    }
    if (showsFeedback(node)) row += 0.45;
    return box;
  };
  place(root, 0, 0, null);
  return { boxes, rows: row };
}

// Finished work folds by itself (a SUCCESS subtree off the running path), so the live part of
// the tree stays in view; a click unfolds it, another folds it again.
function isFolded(node) {
  if (view.collapsed.has(node.id)) return true;
  if (view.expanded.has(node.id)) return false;
  return node.status === "SUCCESS" && node.type !== "root" &&
    !(view.shown && view.shown.running_path.includes(node.id));
}

function showsFeedback(node) {
  return node.status === "FAILURE" && !node.children.length && node.feedback_message &&
    !node.name.includes(node.feedback_message);
}

function countBelow(node) {
  return node.children.reduce((n, c) => n + 1 + countBelow(c), 0);
}

function shapeFor(box) {
  const { w, node } = box, h = NODE_H;
  if (node.type === "decorator") {
    const k = 9;
    return sv("polygon", { class: "shape",
      points: `${k},0 ${w - k},0 ${w},${h / 2} ${w - k},${h} ${k},${h} 0,${h / 2}` });
  }
  if (node.type === "leaf") {
    const attrs = { class: "shape", x: 0, y: 0, width: w, height: h, rx: h / 2 };
    if (CONDITIONS.has(node.class)) attrs["stroke-dasharray"] = "4 3";
    return sv("rect", attrs);
  }
  if (node.type === "subtree") {
    const g = sv("g");
    g.append(sv("rect", { class: "shape", x: 0, y: 0, width: w, height: h, rx: 3 }));
    g.append(sv("rect", { class: "shape", x: 3, y: 3, width: w - 6, height: h - 6, rx: 2,
      fill: "none", "stroke-width": 0.8 }));
    return g;
  }
  return sv("rect", { class: "shape", x: 0, y: 0, width: w, height: h, rx: 5 });
}

function drawTree(s) {
  const svg = $("tree");
  const { boxes, rows } = layout(s.tree);
  const onPath = new Set(s.running_path);
  const tip = s.running_path[s.running_path.length - 1];
  const width = Math.max(...boxes.map((b) => b.x + b.w)) + 2 * PAD + 60;
  const height = Math.max(rows, 1) * ROW_H + 2 * PAD;
  svg.setAttribute("width", width);
  svg.setAttribute("height", height);
  svg.setAttribute("viewBox", `${-PAD} ${-PAD} ${width} ${height}`);

  const edges = sv("g"), nodes = sv("g");
  for (const box of boxes) {
    const { node } = box;
    if (box.parent) {
      const p = box.parent, x1 = p.x + p.w, y1 = p.y + NODE_H / 2;
      const x2 = box.x, y2 = box.y + NODE_H / 2, mx = x1 + GAP_X / 2;
      const hot = onPath.has(node.id) && onPath.has(p.node.id);
      edges.append(sv("path", { class: `edge${hot ? " onpath" : ""}`,
        d: `M${x1},${y1} H${mx} V${y2} H${x2}` }));
    }
    const classes = ["node", node.type, node.status];
    if (onPath.has(node.id)) classes.push("onpath");
    if (node.id === tip) classes.push("tip");
    if (view.seen.size && !view.seen.has(node.id)) classes.push("fresh");
    if (node.children.length) classes.push("clickable");
    const g = sv("g", { class: classes.join(" "), transform: `translate(${box.x},${box.y})`,
                        "data-id": node.id, "data-type": node.type, "data-status": node.status });
    const title = sv("title", {}, `${node.class} · ${node.status}` +
      (node.feedback_message ? ` · ${node.feedback_message}` : ""));
    g.append(title, shapeFor(box));
    let tx = 11;
    if (box.badge) {
      g.append(sv("text", { class: "badge", x: tx, y: 17 }, box.badge));
      tx += 2 * CHAR_W;
    }
    g.append(sv("text", { x: tx, y: 17 }, box.text));
    if (node.type !== "root") {
      g.append(sv("circle", { class: `status-dot ${node.status}`, cx: box.w - 1, cy: 1, r: 4 }));
    }
    if (box.folded) {
      g.append(sv("text", { class: "fold", x: box.w + 6, y: 17 }, `▸ ${countBelow(node)} hidden`));
    }
    if (showsFeedback(node)) {
      g.append(sv("text", { class: "feedback", x: 12, y: NODE_H + 11 }, node.feedback_message));
    }
    if (node.children.length) {
      g.addEventListener("click", () => {
        const folded = isFolded(node);
        view.collapsed.delete(node.id);
        view.expanded.delete(node.id);
        (folded ? view.expanded : view.collapsed).add(node.id);
        drawTree(view.shown);
      });
    }
    nodes.append(g);
  }
  svg.replaceChildren(edges, nodes);
  view.seen = new Set(boxes.map((b) => b.node.id));
  $("notation").textContent = s.notation;
  // keep the working node in sight while the tree grows
  const tipNode = tip && svg.querySelector(`g.node.tip`);
  if (tipNode && view.live) {
    const scroller = svg.parentElement, b = boxes.find((x) => x.node.id === tip);
    if (b && (b.y + PAD > scroller.scrollTop + scroller.clientHeight - 40 ||
              b.y + PAD < scroller.scrollTop)) {
      scroller.scrollTop = Math.max(0, b.y - scroller.clientHeight / 2);
    }
    if (b && b.x + b.w + PAD > scroller.scrollLeft + scroller.clientWidth) {
      scroller.scrollLeft = Math.max(0, b.x + b.w + PAD - scroller.clientWidth + 40);
    }
  }
}

function drawLegend() {
  const legend = $("legend");
  for (const [name, colour] of [["running", "--run"], ["success", "--ok"], ["failure", "--fail"],
                                ["not run", "--idle"], ["running path", "--path"]]) {
    const swatch = el("i");
    swatch.style.background = `var(${colour})`;
    legend.append(swatch, document.createTextNode(name));
  }
}

// ---- world -------------------------------------------------------------------------------
const NAMED = /^[a-z]{3,20}$/;
function colourOf(thing) {
  const c = String((thing.attributes || {}).color || "");
  return NAMED.test(c) && CSS.supports("color", c) ? c : "#9aa3ad";
}

function drawWorld(w) {
  const svg = $("world");
  $("world-desc").textContent = `· ${w.domain} · t = ${w.time_s.toFixed(1)} s`;
  const regions = w.regions || {};
  const [ax, ay] = w.axes || [0, 1]; // the map's plane: x–y, or x–z where y is up
  const xs = [], ys = [];
  for (const r of Object.values(regions)) {
    xs.push(r.center[0] - r.half[0], r.center[0] + r.half[0]);
    ys.push(r.center[1] - r.half[1], r.center[1] + r.half[1]);
  }
  // parts of the robot (its brakes) go where the robot goes: not drawn as things of the map
  const parts = new Set(w.relations.filter((r) => r[0] === "of" && r[2] === "robot")
    .map((r) => r[1]));
  // and "here" (a spot that is wherever the robot is) is the robot's own position
  // things with no place of their own ("placed": false: a content, a knob) are not drawn; the
  // robot is, unless it is an arm whose gripper is drawn instead
  const armed = w.objects.some((o) => o.type === "gripper");
  const drawn = w.objects.filter((o) => (o.attributes || {}).placed !== false &&
    (o.type === "gripper" || !parts.has(o.id)) && o.type !== "spot" &&
    (!(o.id in regions) && (o.type !== "robot" || !armed) || !Object.keys(regions).length));
  for (const o of drawn) { xs.push(o.position[ax]); ys.push(o.position[ay]); }
  if (w.bounds) { xs.push(w.bounds[0][0], w.bounds[1][0]); ys.push(w.bounds[0][1], w.bounds[1][1]); }
  if (!xs.length) { xs.push(-1, 1); ys.push(-1, 1); }
  const pad = 0.15, W = 380, H = 250;
  const x0 = Math.min(...xs) - pad, x1 = Math.max(...xs) + pad;
  const y0 = Math.min(...ys) - pad, y1 = Math.max(...ys) + pad;
  const k = Math.min(W / (x1 - x0), H / (y1 - y0));
  const ox = (W - k * (x1 - x0)) / 2, oy = (H - k * (y1 - y0)) / 2;
  const X = (x) => ox + (x - x0) * k, Y = (y) => H - oy - (y - y0) * k; // y up
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
  const g = sv("g");
  const fills = { table: "#e4cfa8", bin: "#59616d", box: "#c89b63" };
  for (const [name, r] of Object.entries(regions)) {
    const [cx, cy] = r.center, [hx, hy] = r.half;
    g.append(sv("rect", { x: X(cx - hx), y: Y(cy + hy), width: 2 * hx * k, height: 2 * hy * k,
      rx: 6, fill: fills[name] || "#dde2e8", stroke: "#00000022", "data-region": name }));
    const own = w.objects.find((o) => o.id === name);
    const states = own && Array.isArray((own.attributes || {}).states) &&
      own.attributes.states.length ? ` (${own.attributes.states.join(", ")})` : "";
    g.append(sv("text", { class: `region-label${name === "bin" ? " dark" : ""}`,
      x: X(cx - hx) + 6, y: Y(cy + hy) + 14 }, name + states));
  }
  if (!Object.keys(regions).length) drawGrid(g, x0, x1, y0, y1, X, Y);
  const gripper = w.objects.find((o) => o.type === "gripper");
  const order = drawn.filter((o) => o.type !== "gripper");
  for (const o of order) drawThing(g, o, X, Y, k, ax, ay);
  if (gripper) drawGripper(g, gripper, X, Y);
  svg.replaceChildren(g);
  const chips = $("relations");
  chips.replaceChildren(...w.relations.map((r) =>
    el("li", {}, `${r[0]}(${r.slice(1).join(", ")})`)));
}

function drawGrid(g, x0, x1, y0, y1, X, Y) {
  for (let x = Math.ceil(x0); x <= x1; x++) {
    g.append(sv("line", { x1: X(x), x2: X(x), y1: Y(y0), y2: Y(y1), stroke: "#d5dae1" }));
  }
  for (let y = Math.ceil(y0); y <= y1; y++) {
    g.append(sv("line", { x1: X(x0), x2: X(x1), y1: Y(y), y2: Y(y), stroke: "#d5dae1" }));
  }
}

function drawThing(g, o, X, Y, k, ax = 0, ay = 1) {
  const x = o.position[ax], y = o.position[ay];
  const a = o.attributes || {};
  const states = Array.isArray(a.states) && a.states.length ? ` (${a.states.join(", ")})` : "";
  const held = Array.isArray(a.holding) && a.holding.length ? ` ⟨${a.holding.join(", ")}⟩` : "";
  if (o.type === "block") {
    const s = Math.max(12, 0.07 * k);
    g.append(sv("rect", { x: X(x) - s / 2, y: Y(y) - s / 2, width: s, height: s, rx: 3,
      fill: colourOf(o), stroke: "#00000055", "data-id": o.id, "data-color":
      (o.attributes || {}).color || "" }));
    g.append(sv("text", { x: X(x) + s / 2 + 3, y: Y(y) + 4 }, o.id));
    return;
  }
  if (o.type === "robot") {
    const r = 11;
    g.append(sv("circle", { cx: X(x), cy: Y(y), r, fill: "#2f6fe4", "data-id": o.id }));
    g.append(sv("text", { x: X(x) - r, y: Y(y) - r - 4 }, o.id + held)); // above: places right
    return;
  }
  const bell = o.type === "bell";
  g.append(sv("circle", { cx: X(x), cy: Y(y), r: bell ? 8 : 5, fill: bell ? "#e6b800" : "#6b7280",
    stroke: "#fff", "data-id": o.id }));
  g.append(sv("text", { x: X(x) + 9, y: Y(y) + 4 }, o.id + states));
}

function drawGripper(g, o, X, Y) {
  const [x, y, z] = o.position, a = o.attributes || {};
  const cx = X(x), cy = Y(y), r = 10 + 10 * Math.max(0, Math.min(1, z / 0.3));
  const gap = a.open ? r * 0.8 : r * 0.35;
  const group = sv("g", { "data-id": o.id, opacity: 0.9 });
  group.append(sv("circle", { cx, cy, r, fill: "none", stroke: "#1d2330", "stroke-width": 2,
                              "stroke-dasharray": a.moving ? "4 3" : "none" }));
  group.append(sv("line", { x1: cx - gap, x2: cx - gap, y1: cy - r * 0.6, y2: cy + r * 0.6,
                            stroke: "#1d2330", "stroke-width": 3 }));
  group.append(sv("line", { x1: cx + gap, x2: cx + gap, y1: cy - r * 0.6, y2: cy + r * 0.6,
                            stroke: "#1d2330", "stroke-width": 3 }));
  group.append(sv("text", { x: cx + r + 3, y: cy - r + 4 }, a.holding ? `gripper ⟨${a.holding}⟩`
                                                                   : "gripper"));
  g.append(group);
}

// ---- method library ----------------------------------------------------------------------
function methodCard(m) {
  const card = el("div", { class: `method${m.learned ? " learned" : ""}`, "data-label": m.label });
  const tag = m.primitive ? "primitive" : m.learned ? "learned" : "given";
  card.append(el("span", { class: "tag" }, tag), el("div", { class: "sig" }, m.signature));
  if (m.doc) card.append(el("div", { class: "doc" }, m.doc));
  const dl = el("dl");
  const row = (name, value) => { if (value) dl.append(el("dt", {}, name), el("dd", {}, value)); };
  row("pre", m.preconditions.join(", "));
  row("effects", m.effects.join(", "));
  row("body", m.body);
  row("taught as", m.words ? `“${m.words}”` : "");
  if (dl.children.length) card.append(dl);
  const xml = `/api/btcpp?method=${encodeURIComponent(m.label)}`;
  card.append(el("a", { class: "download", href: xml, download: "" }, "BT.CPP XML"));
  return card;
}

let methodsKey = "";
function drawMethods(methods) {
  const key = JSON.stringify(methods);
  if (key === methodsKey) return;
  methodsKey = key;
  const box = $("methods");
  const composite = methods.filter((m) => !m.primitive);
  const prims = methods.filter((m) => m.primitive);
  const details = el("details", { class: "prims" });
  details.append(el("summary", {}, `Primitives (${prims.length})`), ...prims.map(methodCard));
  box.replaceChildren(...composite.map(methodCard), details);
}

// ---- timeline ----------------------------------------------------------------------------
function drawScrub() {
  const scrub = $("scrub");
  scrub.max = Math.max(0, view.ticks.length - 1);
  if (view.live) {
    scrub.value = scrub.max;
    $("scrub-label").textContent = `live · ${view.ticks.length} kept`;
  }
}

function noteTick(tick) {
  if (!view.ticks.length || view.ticks[view.ticks.length - 1] < tick) view.ticks.push(tick);
  // the server keeps only `capacity` snapshots: forget the ones it has dropped
  if (view.ticks.length > view.capacity) view.ticks.splice(0, view.ticks.length - view.capacity);
}

async function loadTimeline() {
  const r = await fetch("/api/timeline");
  if (r.ok) {
    const index = await r.json();
    view.capacity = index.capacity;
    view.ticks = index.ticks.map((t) => t.tick);
  }
  drawScrub();
}

function goLive() {
  view.live = true;
  document.body.classList.remove("history");
  $("live").classList.add("on");
  if (view.latest) render(view.latest, true);
  drawScrub();
}

$("scrub").addEventListener("input", async (event) => {
  const scrub = event.target;
  const fraction = Number(scrub.value) / Math.max(1, Number(scrub.max));
  const entering = view.live;
  view.live = false;
  document.body.classList.add("history");
  $("live").classList.remove("on");
  // the live stream is paced, so this page saw only some of the kept ticks: use the server's
  if (entering) await loadTimeline();
  const position = Math.round(fraction * Math.max(0, view.ticks.length - 1));
  scrub.value = position;
  const tick = view.ticks[position];
  if (tick === undefined) return;
  $("scrub-label").textContent = `tick ${tick} (past)`;
  const r = await fetch(`/api/timeline/${tick}`);
  if (!r.ok) { // dropped from the server's window meanwhile: re-read the index
    await loadTimeline();
    $("scrub-label").textContent = "that tick is no longer kept";
    return;
  }
  const snap = await r.json();
  if (!view.live) render(snap, true);
});
$("live").addEventListener("click", goLive);

// ---- wiring ------------------------------------------------------------------------------
function render(s, force = false) {
  view.shown = s;
  drawHeader(s);
  drawTranscript(view.lines.slice(0, s.transcript.total), force);
  drawTree(s);
  drawWorld(s.world);
  drawMethods(s.methods);
}

function onSnapshot(s) {
  takeTranscript(s.transcript);
  view.latest = s;
  noteTick(s.tick);
  if (!view.drawPending) { // redraw at most once per turn of the event loop: the newest wins
    view.drawPending = true;
    setTimeout(() => {
      view.drawPending = false;
      if (view.live && view.latest) render(view.latest);
      drawScrub();
    }, 0);
  }
}

function connect() {
  const conn = $("conn");
  const source = new EventSource("/api/events");
  source.addEventListener("open", () => { conn.textContent = "live"; conn.className = "conn up"; });
  source.addEventListener("error", () => {
    conn.textContent = "reconnecting"; conn.className = "conn down";
  });
  source.addEventListener("snapshot", (event) => onSnapshot(JSON.parse(event.data)));
}

drawLegend();
fetch("/api/state").then((r) => r.json()).then((s) => { onSnapshot(s); loadTimeline(); });
connect();

// teachbot live view: plain JS, no build step, nothing fetched from elsewhere.
// With a token, open the page as /#token=TOKEN (or type it into the form the page shows): it
// is sent as a bearer header (and to the WebSocket as ?token=, which browsers cannot give
// headers), and kept in this browser's localStorage for the next visit.
"use strict";
const $ = (id) => document.getElementById(id);
let token = new URLSearchParams(location.hash.slice(1)).get("token") || localStorage.getItem("teachbot-token");
let frameSize = null;
let lastState = null;
let justLearned = null;
let objects = [];
let lastPerceptionAt = 0;

// what the dialogue's states mean to the person in front of the robot
const STATES = {
  idle: "ready: show or point at something and name it",
  awaiting_view: "waiting to see the object",
  awaiting_label: "waiting for the object's name",
  awaiting_confirmation: "asking you: am I right?",
};
const GESTURES = { point: "pointing", show: "showing an object", speak: "talking", none: "no gesture" };

function authHeaders(extra) {
  const headers = Object.assign({}, extra || {});
  if (token) headers.Authorization = "Bearer " + token;
  return headers;
}

function api(path, options = {}) {
  return fetch(path, Object.assign({}, options, { headers: authHeaders(options.headers) })).then(async (r) => {
    const body = r.headers.get("content-type")?.includes("json") ? await r.json() : null;
    if (!r.ok) {
      const err = new Error((body && body.error) || r.statusText);
      err.status = r.status;
      err.body = body;
      throw err;
    }
    return body;
  });
}

function setState(state) {
  if (!state) return;
  lastState = state;
  $("state").textContent = state;
  $("state-text").textContent = STATES[state] || state.replace(/_/g, " ");
  showAnswerButtons();
}

function showAnswerButtons() {
  // every yes/no question the robot asks ("... Am I right?", "Sorry, was that X?", "Shall I
  // take back the X?") leaves it awaiting_confirmation: the state says when to offer buttons
  $("answer").hidden = lastState !== "awaiting_confirmation";
}

function line(li, cls, text) {
  const div = document.createElement("div");
  div.className = cls;
  div.textContent = text;
  li.appendChild(div);
}

function addTurn(turn) {
  if (turn.event && turn.event !== "utterance" && !turn.reply) return;
  if (!turn.event && !turn.heard && !turn.reply) return;
  const li = document.createElement("li");
  li.className = "turn";
  const heard = turn.heard !== undefined && turn.heard !== null && (turn.event === "utterance" || turn.heard);
  if (heard) {
    line(li, "heard", "heard: \u201c" + (turn.heard || "") + "\u201d");
    line(li, "understood", "understood: " + (turn.intent || "-") + (turn.label ? " \u00b7 " + turn.label : "") +
      (turn.answer ? " \u00b7 answer " + turn.answer : ""));
  }
  line(li, "replied", "robot: " + (turn.reply || "(listening)"));
  append(li);
  setState(turn.state);
}

function addNote(text) {
  const li = document.createElement("li");
  line(li, "note", text);
  append(li);
}

function append(li) {
  const list = $("transcript");
  list.appendChild(li);
  while (list.children.length > 200) list.firstElementChild.remove();
  list.scrollTop = list.scrollHeight;
}

function memoryNote(m) {
  if (m.via === "turn") return null; // the turn itself is in the transcript
  const who = m.origin === "fleet" ? "another robot " : "";
  if (m.op === "learn") return who + "learned " + m.label;
  if (m.op === "forget") return who + "forgot " + m.label;
  if (m.op === "rename") return who + "renamed " + m.old_label + " to " + m.label;
  return m.op ? who + m.op + " " + (m.label || "") : null;
}

function memoryEvent(m, live) {
  if ((m.op === "learn" || m.op === "rename") && m.label) justLearned = m.label;
  if (m.op === "forget" && m.label === justLearned) justLearned = null;
  const note = memoryNote(m);
  if (note) addNote(note);
  if (live && m.objects) showObjects(m.objects);
}

function showPerception(p) {
  frameSize = p.size;
  lastPerceptionAt = Date.now();
  $("interaction").textContent = GESTURES[p.interaction] || p.interaction;
  $("hands").textContent = "\u00b7 " + p.hands.length + (p.hands.length === 1 ? " hand" : " hands");
  $("target-text").textContent = p.target ? "\u00b7 object found (red box)" : "\u00b7 no object found";
  loadFrame();
}

function loadFrame() {
  const img = $("frame");
  fetch("/frames/latest?t=" + Date.now(), { headers: authHeaders() })
    .then((r) => (r.ok ? r.blob() : null))
    .then((blob) => {
      if (!blob) return;
      const old = img.src;
      img.onload = () => { if (old.startsWith("blob:")) URL.revokeObjectURL(old); };
      img.src = URL.createObjectURL(blob);
      $("no-frame").hidden = true;
    });
}

function thumbnail(img, label) {
  fetch("/objects/" + encodeLabel(label) + "/thumbnail?t=" + Date.now(), { headers: authHeaders() })
    .then((r) => (r.ok ? r.blob() : null))
    .then((blob) => { if (blob) img.src = URL.createObjectURL(blob); });
}

// a label may hold "/" (the route takes a path): encode each part, keep the slashes
function encodeLabel(label) { return label.split("/").map(encodeURIComponent).join("/"); }

function showObjects(list) {
  objects = list;
  const gallery = $("gallery");
  gallery.replaceChildren();
  for (const o of list) {
    const card = $("object-card").content.firstElementChild.cloneNode(true);
    card.dataset.label = o.label;
    card.querySelector(".name").textContent = o.label;
    card.querySelector(".views").textContent = o.views + (o.views === 1 ? " view" : " views");
    if (o.label === justLearned) {
      card.classList.add("just-learned");
      card.querySelector(".badge").hidden = false;
    }
    const img = card.querySelector(".thumb");
    img.alt = o.label;
    thumbnail(img, o.label);
    card.querySelector(".rename").onclick = () => {
      const name = prompt("New name for " + o.label, o.label);
      if (name && name !== o.label) {
        api("/objects/" + encodeLabel(o.label), {
          method: "PATCH", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ label: name }),
        }).then((r) => showObjects(r.objects)).catch((e) => alert(e.message));
      }
    };
    card.querySelector(".forget").onclick = () => {
      if (confirm("Forget " + o.label + "?")) {
        api("/objects/" + encodeLabel(o.label), { method: "DELETE" })
          .then((r) => showObjects(r.objects)).catch((e) => alert(e.message));
      }
    };
    if (o.label === justLearned) gallery.prepend(card); else gallery.appendChild(card);
  }
  $("count").textContent = "(" + list.length + ")";
  $("empty").hidden = list.length > 0;
}

function connected(on, text) {
  $("connection").textContent = text;
  $("connection").className = "pill " + (on ? "on" : "off");
}

function connect() {
  const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/events" +
    (token ? "?token=" + encodeURIComponent(token) : "");
  const ws = new WebSocket(url);
  let opened = false;
  ws.onopen = () => { opened = true; connected(true, "live"); $("token-form").hidden = true; refresh(); };
  ws.onclose = () => {
    if (!opened) {
      // a refused WebSocket says nothing to the page: ask the API why
      api("/state").then(() => { connected(false, "disconnected"); setTimeout(connect, 1000); })
        .catch((e) => {
          if (e.status === 401) {
            connected(false, token ? "wrong token" : "needs a token");
            $("token-form").hidden = false;
          } else {
            connected(false, "disconnected");
            setTimeout(connect, 1000);
          }
        });
      return;
    }
    connected(false, "disconnected");
    setTimeout(connect, 1000);
  };
  ws.onmessage = (m) => {
    const event = JSON.parse(m.data);
    if (event.type === "turn") {
      addTurn(event);
      // a gesture's turn without a perception report just before it: a view posted to /views
      if (event.event === "interaction" && Date.now() - lastPerceptionAt > 1500) {
        $("interaction").textContent = GESTURES[event.interaction] || "an object view";
        $("hands").textContent = "";
        $("target-text").textContent = "\u00b7 the view the robot was given";
        loadFrame();
      }
    } else if (event.type === "perception") showPerception(event);
    else if (event.type === "memory") memoryEvent(event, true);
  };
}

function refresh() {
  // the conversation so far (the server keeps it: a reload or a second viewer sees it too)
  api("/history").then((entries) => {
    $("transcript").replaceChildren();
    for (const e of entries) {
      if (e.type === "turn") addTurn(e);
      else if (e.type === "memory") memoryEvent(e, false);
    }
    return api("/state");
  }).then((s) => {
    setState(s.state);
    showObjects(s.objects);
    if (s.perception) showPerception(s.perception);
    else {
      $("interaction").textContent = "";
      loadFrame();
    }
  }).catch(() => null);
}

function checkReady() {
  fetch("/ready").then((r) => r.json()).then((r) => {
    const memory = r.checks && r.checks.memory;
    $("fleet").hidden = !memory || memory.ok;
    if (memory && !memory.ok) $("fleet").title = memory.reason || "";
  }).catch(() => null);
}

function say(text) {
  return api("/utterances", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ text }) })
    .catch((err) => { $("mic-status").textContent = err.message; });
}

$("say").onsubmit = (e) => {
  e.preventDefault();
  const text = $("say-text").value.trim();
  if (!text) return;
  $("say-text").value = "";
  say(text);
};
$("yes").onclick = () => say("yes");
$("no").onclick = () => say("no");
$("token-form").onsubmit = (e) => {
  e.preventDefault();
  token = $("token-input").value.trim();
  if (token) localStorage.setItem("teachbot-token", token);
  connect();
};
if (new URLSearchParams(location.hash.slice(1)).get("token")) localStorage.setItem("teachbot-token", token);

// ---- the microphone: the browser records, the robot's own recogniser listens ----------------
// Recorded with the Web Audio API at the device's rate, mono; it stops by itself after a
// second of quiet following speech (or 15 s), or with a second click; sent as a WAV body to
// POST /utterances, the same path a robot's microphone process takes.
let recording = null;

async function startMic() {
  if (!navigator.mediaDevices || !navigator.mediaDevices.getUserMedia) {
    $("mic-status").textContent = "The microphone needs this page on https or on localhost.";
    return;
  }
  let stream;
  try {
    stream = await navigator.mediaDevices.getUserMedia({ audio: { channelCount: 1, echoCancellation: true, noiseSuppression: true } });
  } catch (err) {
    $("mic-status").textContent = "No microphone: " + err.message;
    return;
  }
  const ctx = new AudioContext();
  const source = ctx.createMediaStreamSource(stream);
  const node = ctx.createScriptProcessor(4096, 1, 1);
  const rec = { stream, ctx, source, node, chunks: [], voiced: false, quiet: 0, seconds: 0, started: performance.now() };
  node.onaudioprocess = (e) => {
    if (recording !== rec) return;
    const x = e.inputBuffer.getChannelData(0);
    rec.chunks.push(new Float32Array(x));
    let sum = 0;
    for (let i = 0; i < x.length; i++) sum += x[i] * x[i];
    const seconds = x.length / ctx.sampleRate;
    rec.seconds += seconds;
    if (Math.sqrt(sum / x.length) > 0.015) {
      if (!rec.voiced) rec.voicedAt = rec.seconds;
      rec.voiced = true;
      rec.quiet = 0;
    } else if (rec.voiced) rec.quiet += seconds;
    if ((rec.voiced && rec.quiet > 1.0) || rec.seconds > 15) stopMic();
  };
  source.connect(node);
  node.connect(ctx.destination);
  recording = rec;
  $("mic").setAttribute("aria-pressed", "true");
  $("mic").textContent = "\u25a0 Stop";
  $("mic-status").textContent = "listening\u2026";
}

function stopMic() {
  const rec = recording;
  if (!rec) return;
  recording = null;
  rec.source.disconnect();
  rec.node.disconnect();
  rec.stream.getTracks().forEach((t) => t.stop());
  const rate = rec.ctx.sampleRate;
  rec.ctx.close();
  // for tools and tests: how long it recorded, and when the voice began
  $("mic").dataset.recorded = rec.seconds.toFixed(2) + " s, voice from " + (rec.voicedAt || 0).toFixed(2) + " s, " +
    ((performance.now() - rec.started) / 1000).toFixed(2) + " s wall";
  $("mic").setAttribute("aria-pressed", "false");
  $("mic").textContent = "\u25cf Talk";
  $("mic-status").textContent = "thinking\u2026";
  api("/utterances", { method: "POST", headers: { "Content-Type": "audio/wav" }, body: wav(rec.chunks, rate) })
    .then((turn) => { $("mic-status").textContent = turn.heard ? "" : "I heard nothing; try again closer to the microphone."; })
    .catch((err) => { $("mic-status").textContent = err.message; });
}

function wav(chunks, rate) {
  const n = chunks.reduce((a, c) => a + c.length, 0);
  const buf = new ArrayBuffer(44 + 2 * n);
  const v = new DataView(buf);
  const text = (o, s) => { for (let i = 0; i < s.length; i++) v.setUint8(o + i, s.charCodeAt(i)); };
  text(0, "RIFF"); v.setUint32(4, 36 + 2 * n, true); text(8, "WAVE"); text(12, "fmt ");
  v.setUint32(16, 16, true); v.setUint16(20, 1, true); v.setUint16(22, 1, true);
  v.setUint32(24, rate, true); v.setUint32(28, rate * 2, true); v.setUint16(32, 2, true); v.setUint16(34, 16, true);
  text(36, "data"); v.setUint32(40, 2 * n, true);
  let o = 44;
  for (const c of chunks) for (let i = 0; i < c.length; i++, o += 2) v.setInt16(o, Math.max(-1, Math.min(1, c[i])) * 0x7fff, true);
  return new Blob([buf], { type: "audio/wav" });
}

$("mic").onclick = () => (recording ? stopMic() : startMic());
connect();
checkReady();
setInterval(checkReady, 5000);

// teachbot live view: plain JS, no build step, nothing fetched from elsewhere.
// With a token, open the page as /#token=TOKEN: it is sent as a bearer header (and to the
// WebSocket as ?token=, which browsers cannot give headers).
"use strict";
const token = new URLSearchParams(location.hash.slice(1)).get("token");
const $ = (id) => document.getElementById(id);
let frameSize = null;
let lastPerception = null;

function api(path, options = {}) {
  const headers = Object.assign({}, options.headers || {});
  if (token) headers.Authorization = "Bearer " + token;
  return fetch(path, Object.assign({}, options, { headers })).then(async (r) => {
    const body = r.headers.get("content-type")?.includes("json") ? await r.json() : null;
    if (!r.ok) throw new Error((body && body.error) || r.statusText);
    return body;
  });
}

function setState(state) { if (state) $("state").textContent = state; }

function addTurn(turn) {
  if (turn.event !== "utterance" && !turn.reply) return;
  const li = document.createElement("li");
  li.className = "turn";
  const state = document.createElement("span");
  state.className = "turn-state";
  state.textContent = turn.state || "";
  li.appendChild(state);
  if (turn.event === "utterance") {
    const heard = document.createElement("div");
    heard.className = "heard";
    heard.textContent = "heard: \u201c" + (turn.heard || "") + "\u201d";
    li.appendChild(heard);
    const understood = document.createElement("div");
    understood.className = "understood";
    understood.textContent = "understood: " + (turn.intent || "-") + (turn.label ? " \u00b7 " + turn.label : "") +
      (turn.answer ? " \u00b7 answer " + turn.answer : "");
    li.appendChild(understood);
  }
  const replied = document.createElement("div");
  replied.className = "replied";
  replied.textContent = "robot: " + (turn.reply || "(no reply)");
  li.appendChild(replied);
  $("transcript").appendChild(li);
  li.scrollIntoView({ block: "nearest" });
  setState(turn.state);
}

function placeBox() {
  const box = $("target-box");
  const img = $("frame");
  const target = lastPerception && lastPerception.target;
  if (!target || !frameSize || !img.clientWidth) { box.hidden = true; return; }
  const s = img.clientWidth / frameSize[0];
  const [x, y, w, h] = target.box;
  Object.assign(box.style, { left: x * s + "px", top: y * s + "px", width: w * s + "px", height: h * s + "px" });
  box.hidden = false;
}

function showPerception(p) {
  lastPerception = p;
  frameSize = p.size;
  $("interaction").textContent = p.interaction;
  $("hands").textContent = p.hands.length + (p.hands.length === 1 ? " hand" : " hands");
  $("target-text").textContent = p.target ? "target box " + p.target.box.join(", ") : "no target";
  $("perceive-ms").textContent = "(" + Math.round(p.ms) + " ms)";
  loadFrame();
}

function loadFrame() {
  const img = $("frame");
  fetch("/frames/latest?t=" + Date.now(), { headers: token ? { Authorization: "Bearer " + token } : {} })
    .then((r) => (r.ok ? r.blob() : null))
    .then((blob) => {
      if (!blob) return;
      const old = img.src;
      img.onload = () => { placeBox(); if (old.startsWith("blob:")) URL.revokeObjectURL(old); };
      img.src = URL.createObjectURL(blob);
      $("no-frame").hidden = true;
    });
}

function thumbnail(img, label) {
  fetch("/objects/" + encodeURIComponent(label) + "/thumbnail?t=" + Date.now(),
        { headers: token ? { Authorization: "Bearer " + token } : {} })
    .then((r) => (r.ok ? r.blob() : null))
    .then((blob) => { if (blob) img.src = URL.createObjectURL(blob); });
}

function showObjects(objects) {
  const gallery = $("gallery");
  gallery.replaceChildren();
  for (const o of objects) {
    const card = $("object-card").content.firstElementChild.cloneNode(true);
    card.dataset.label = o.label;
    card.querySelector(".name").textContent = o.label;
    card.querySelector(".views").textContent = o.views + (o.views === 1 ? " view" : " views");
    const img = card.querySelector(".thumb");
    img.alt = o.label;
    thumbnail(img, o.label);
    card.querySelector(".rename").onclick = () => {
      const name = prompt("New name for " + o.label, o.label);
      if (name && name !== o.label) {
        api("/objects/" + encodeURIComponent(o.label), {
          method: "PATCH", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ label: name }),
        }).then((r) => showObjects(r.objects)).catch((e) => alert(e.message));
      }
    };
    card.querySelector(".forget").onclick = () => {
      if (confirm("Forget " + o.label + "?")) {
        api("/objects/" + encodeURIComponent(o.label), { method: "DELETE" })
          .then((r) => showObjects(r.objects)).catch((e) => alert(e.message));
      }
    };
    gallery.appendChild(card);
  }
  $("count").textContent = "(" + objects.length + ")";
  $("empty").hidden = objects.length > 0;
}

function connect() {
  const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/events" +
    (token ? "?token=" + encodeURIComponent(token) : "");
  const ws = new WebSocket(url);
  ws.onopen = () => { $("connection").textContent = "live"; $("connection").className = "pill on"; refresh(); };
  ws.onclose = () => {
    $("connection").textContent = "disconnected"; $("connection").className = "pill off";
    setTimeout(connect, 1000);
  };
  ws.onmessage = (m) => {
    const event = JSON.parse(m.data);
    if (event.type === "turn") addTurn(event);
    else if (event.type === "perception") showPerception(event);
    else if (event.type === "memory") showObjects(event.objects);
  };
}

function refresh() {
  api("/state").then((s) => { setState(s.state); showObjects(s.objects); if (s.perception) showPerception(s.perception); })
    .catch(() => null);
}

$("say").onsubmit = (e) => {
  e.preventDefault();
  const text = $("say-text").value.trim();
  if (!text) return;
  $("say-text").value = "";
  api("/utterances", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ text }) })
    .catch((err) => alert(err.message));
};
window.addEventListener("resize", placeBox);
connect();

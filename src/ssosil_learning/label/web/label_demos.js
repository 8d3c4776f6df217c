// The labelling page: every demo as an animation of its frames, grouped by cluster, the
// proposed ones first; a task name per demo or per cluster; "save" downloads labels.yaml.
// Runs from disk: no server, no network, no other script.
"use strict";

(function () {
  const data = JSON.parse(document.getElementById("page-data").textContent);
  const demos = data.demos;
  const thumb = data.thumb;
  const cards = [];          // per demo: its card element
  const inputs = [];         // per demo: its task field
  const visible = new Set(); // demos in view
  const playing = new Set(); // of those, the ones whose frames have loaded
  let missing = 0;

  // One spelling per task: the labels file refuses names that differ only by case,
  // spaces or underscores, so the page writes them one way.
  function normalise(name) {
    return name.trim().toLowerCase().replace(/[\s_]+/g, "_");
  }
  const isId = (name) => /^-?[0-9]+$/.test(name);

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  function describe(d) {
    const parts = [d.steps + " steps"];
    if (d.source) parts.push(d.source);
    if (d.success === 1) parts.push("success");
    if (d.success === 0) parts.push("failure");
    return parts.join(" · ");
  }

  // The strip loads when its card first comes into view; a strip that does not load (its
  // file deleted) says so on the card and in the header.
  function load(i) {
    const card = cards[i];
    if (card.dataset.state) return;
    card.dataset.state = "loading";
    const img = new Image();
    img.onload = () => {
      const anim = card.querySelector(".anim");
      anim.style.backgroundImage = "url('" + demos[i].strip + "')";
      anim.style.backgroundSize = demos[i].frames * thumb + "px " + thumb + "px";
      card.dataset.state = "loaded";
      if (visible.has(i)) playing.add(i);
    };
    img.onerror = () => {
      card.dataset.state = "missing";
      card.classList.add("missing");
      card.querySelector(".anim").textContent = "frames missing: " + demos[i].strip;
      ++missing;
      document.getElementById("missing").textContent =
        missing + " demo(s) have no frames (" + demos[i].strip + " and others deleted?): " +
        "regenerate the page with label_demos";
    };
    img.src = demos[i].strip;
  }

  function makeCard(i) {
    const d = demos[i];
    const card = el("div", { class: "demo", id: "demo-" + i, "data-index": i, "data-frame": 0 });
    const anim = el("div", { class: "anim", title: d.file });
    anim.style.width = thumb + "px";
    anim.style.height = thumb + "px";
    card.appendChild(anim);
    card.appendChild(el("div", { class: "file" }, d.file));
    card.appendChild(el("div", { class: "note" }, describe(d)));
    if (d.pseudo_task)
      card.appendChild(el("div", { class: "pseudo" },
        "guess: " + d.pseudo_task + " (" + Math.round(100 * d.confidence) + " % sure)"));
    const input = el("input", { class: "task", list: "task-names", "data-file": d.file,
                                placeholder: d.pseudo_task || "task name" });
    input.value = d.task || "";
    input.addEventListener("change", () => { input.value = normalise(input.value); update(); });
    card.appendChild(input);
    cards[i] = card;
    inputs[i] = input;
    return card;
  }

  // Cards are made a chunk at a time: the first screen shows at once, the rest follow
  // without blocking the page (8000 demos take seconds to make).
  const pending = [];  // [box, demo index] of the cards still to make
  const CHUNK = 400;

  function section(title, note, members) {
    const s = el("section", { class: "group" });
    s.appendChild(el("h2", {}, title));
    if (note) s.appendChild(note);
    const box = el("div", { class: "demos" });
    for (const i of members) pending.push([box, i]);
    s.appendChild(box);
    return s;
  }

  let seen = null;  // the IntersectionObserver that loads and plays cards in view

  function fill() {
    for (const [box, i] of pending.splice(0, CHUNK)) {
      box.appendChild(makeCard(i));
      if (proposedSet.has(i)) cards[i].classList.add("proposed");
      seen.observe(cards[i]);
    }
    if (pending.length) {
      document.getElementById("status").textContent =
        "showing " + (demos.length - pending.length) + " of " + demos.length + " demos ...";
      setTimeout(fill, 0);
      return;
    }
    document.getElementById("status").textContent = "";
    for (const b of document.querySelectorAll("button")) b.disabled = false;
    update();
    document.body.dataset.ready = "1";
  }

  const proposedSet = new Set(data.proposed);

  function build() {
    const groups = document.getElementById("groups");
    if (data.proposed.length) {
      const s = section("Label these first (" + data.proposed.length + ", proposed by '" +
                        data.proposal + "')", null, data.proposed);
      s.id = "proposed";
      groups.appendChild(s);
    }
    const members = data.clusters.map(() => []);
    demos.forEach((d, i) => { if (!proposedSet.has(i)) members[d.cluster].push(i); });
    members.forEach((m, c) => {
      const bar = el("div", { class: "note" });
      const name = el("input", { class: "cluster-task", list: "task-names",
                                 placeholder: "task of this cluster", "data-cluster": c });
      const apply = el("button", { class: "cluster-apply", "data-cluster": c },
                       "name every unnamed demo of this cluster");
      apply.addEventListener("click", () => {
        const task = normalise(name.value);
        name.value = task;
        if (!task) return;
        for (const i of m) if (!inputs[i].value) inputs[i].value = task;
        update();
      });
      bar.append(name, " ", apply);
      const s = section("Cluster " + (c + 1) + " (" + m.length + " of " + data.clusters[c] +
                        " demos shown here)", bar, m);
      s.id = "cluster-" + c;
      groups.appendChild(s);
    });
    document.getElementById("about").textContent =
      demos.length + " demos of " + data.dataset + " (" + data.env + "), grouped by " +
      data.grouping + ". Name a demo by the task it shows; demos left empty stay unlabelled.";
    seen = new IntersectionObserver((entries) => {
      for (const e of entries) {
        const i = Number(e.target.dataset.index);
        if (e.isIntersecting) {
          visible.add(i);
          if (cards[i].dataset.state === "loaded") playing.add(i);
          else load(i);
        } else {
          visible.delete(i);
          playing.delete(i);
        }
      }
    });
    // Until every card is made, the buttons that act on all demos wait.
    for (const b of document.querySelectorAll("button")) b.disabled = true;
    fill();
  }

  function tasksNamed() {
    const count = new Map();
    inputs.forEach((input) => {
      const t = input.value;
      if (t) count.set(t, (count.get(t) || 0) + 1);
    });
    return count;
  }

  function update() {
    const count = tasksNamed();
    let named = 0;
    inputs.forEach((input, i) => {
      cards[i].classList.toggle("named", !!input.value);
      if (input.value) ++named;
    });
    const list = document.getElementById("task-names");
    list.textContent = "";
    const offered = new Set([...data.task_names, ...count.keys()]);
    for (const t of [...offered].sort()) list.appendChild(el("option", { value: t }));
    const parts = [...count.entries()].sort().map(([t, n]) => t + " (" + n + ")");
    document.getElementById("counts").textContent =
      named + " of " + demos.length + " demos named" + (parts.length ? ": " + parts.join(", ") : "");
  }

  // The labels file, as JSON: JSON is YAML, and the browser writes JSON exactly, so the
  // file reads back as typed.
  function labelsFile() {
    const count = tasksNamed();
    if (count.size === 0) throw new Error("no demo is named yet");
    const lonely = [...count.entries()].filter(([, n]) => n < 2).map(([t]) => t);
    if (lonely.length)
      throw new Error("task(s) " + lonely.join(", ") + " have one labelled demo: a task needs " +
                      "two (a pair to learn from); name another demo of it or clear it");
    const names = [...count.keys()];
    const ids = names.filter(isId);
    if (ids.length && ids.length !== names.length)
      throw new Error("tasks are named (" + names.filter((t) => !isId(t)).join(", ") +
                      ") and numbered (" + ids.join(", ") + "): use names or ids, not both");
    const labelled = [];
    const unlabelled = [];
    demos.forEach((d, i) => {
      const t = inputs[i].value;
      if (t) labelled.push({ file: d.file, task: isId(t) ? Number(t) : t });
      else unlabelled.push(d.file);
    });
    const file = {
      env: data.env,
      dataset_fingerprint: data.fingerprint,
      seed: data.seed,
      labelled_fraction: labelled.length / demos.length,
      held_out_tasks: [],
      labelled: labelled,
      unlabelled: unlabelled,
      validation: [],
      held_out: [],
    };
    if (!ids.length) file.tasks = names.sort();
    return JSON.stringify(file, null, 1) + "\n";
  }

  function save() {
    const status = document.getElementById("status");
    let text;
    try {
      text = labelsFile();
    } catch (e) {
      status.className = "error";
      status.textContent = "not saved: " + e.message;
      return;
    }
    document.getElementById("saved").textContent = text;
    const a = el("a", { href: URL.createObjectURL(new Blob([text], { type: "text/yaml" })),
                        download: "labels.yaml" });
    document.body.appendChild(a);
    a.click();
    a.remove();
    status.className = "ok";
    status.textContent = "saved labels.yaml (your browser's downloads): " +
      JSON.parse(text).labelled.length + " labelled demos";
  }

  // One clock for every animation in view.
  setInterval(() => {
    for (const i of playing) {
      const card = cards[i];
      const frame = (Number(card.dataset.frame) + 1) % demos[i].frames;
      card.dataset.frame = frame;
      card.dataset.shown = Number(card.dataset.shown || 0) + 1;  // frames shown so far
      card.querySelector(".anim").style.backgroundPosition = -frame * thumb + "px 0px";
    }
  }, 150);

  // The doubtful guesses stay for the user to name by hand.
  function acceptGuesses() {
    const sure = Number(document.getElementById("sure").value) / 100;
    demos.forEach((d, i) => {
      if (d.pseudo_task && d.confidence >= sure && !inputs[i].value)
        inputs[i].value = normalise(d.pseudo_task);
    });
    update();
  }

  build();
  document.getElementById("save").addEventListener("click", save);
  document.getElementById("accept").addEventListener("click", acceptGuesses);
  document.getElementById("guesses").hidden = !demos.some((d) => d.pseudo_task);
  document.getElementById("loading").remove();
  window.labelPage = { labelsFile: labelsFile, normalise: normalise };
})();

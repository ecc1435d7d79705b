// The page of `raja preview`: shows the frames the server streams (Server-Sent Events), the
// scene's errors and the figures of each pass, and sends the controls and Save. Plain
// JavaScript, no build step.
'use strict';
(function () {
  const $ = (id) => document.getElementById(id);
  const body = document.body;
  const fields = ['sampler', 'level', 'threshold', 'depth', 'accuracy', 'width', 'height', 'threads'];
  let frames = 0;
  let settings = null;
  let dirty = false;

  function plural(n) {
    if (n >= 1e9) return (n / 1e9).toFixed(2) + ' G';
    if (n >= 1e6) return (n / 1e6).toFixed(2) + ' M';
    if (n >= 1e3) return (n / 1e3).toFixed(1) + ' k';
    return String(n);
  }
  function seconds(ms) { return (ms / 1000).toFixed(ms < 10000 ? 3 : 1) + ' s'; }

  function scale(w) { return Math.max(1, Math.min(3, Math.floor(640 / w))); }

  function showSettings(d) {
    settings = d.settings;
    $('scene').textContent = d.scene;
    $('command').textContent = d.command;
    if (!$('output').value) $('output').value = d.output;
    $('save').disabled = !d.canSave;
    if (!dirty) {
      for (const f of fields) $(f).value = settings[f];
    }
    const s = scale(settings.width);
    $('frame').style.width = (settings.width * s) + 'px';
    $('frame').style.height = (settings.height * s) + 'px';
  }

  function showScene(d) {
    if (d.ok) {
      $('error').hidden = true;
      body.dataset.sceneOk = 'true';
    } else {
      $('error-text').textContent = d.message;
      $('error').hidden = false;
      body.dataset.sceneOk = 'false';
      $('status').textContent = 'the scene does not read: the last good image stays';
    }
  }

  function showFrame(d) {
    const img = $('frame');
    img.src = d.image;
    frames++;
    body.dataset.frames = String(frames);
    body.dataset.generation = String(d.generation);
    img.dataset.generation = String(d.generation);
    img.dataset.pass = String(d.pass);
    img.dataset.partial = String(d.partial);
    const label = 'pass ' + (d.pass + 1) + '/' + d.passes + ': ' + d.name;
    if (d.partial) {
      $('pass').textContent = label + ' (' + Math.round(100 * d.fraction) + '%, over the pass before)';
      $('status').textContent = 'rendering ' + label + ', ' + Math.round(100 * d.fraction) + '%';
      return;
    }
    $('pass').textContent = label + (d.final ? ' (final)' : '');
    $('time').textContent = seconds(d.passMs);
    $('since').textContent = seconds(d.sinceChangeMs);
    $('rays').textContent = plural(d.passRays);
    $('rays-all').textContent = plural(d.rays);
    $('rps').textContent = plural(d.raysPerSecond) + '/s';
    $('err').textContent = d.rms === undefined ? '–'
      : d.rms.toFixed(2) + ' of 255' + (d.psnr !== undefined ? ' (' + d.psnr.toFixed(1) + ' dB)' : ' (no change)');
    const tb = $('passes-body');
    if (d.pass === 0) {
      tb.textContent = '';
      body.dataset.coarseMs = String(d.sinceChangeMs); // the first image, after the change was seen
    }
    const tr = document.createElement('tr');
    for (const v of [d.name, seconds(d.passMs), plural(d.passRays), d.rms === undefined ? '–' : d.rms.toFixed(2)]) {
      const td = document.createElement('td');
      td.textContent = v;
      tr.appendChild(td);
    }
    tb.appendChild(tr);
    if (d.final) {
      body.dataset.finalGeneration = String(d.generation);
      img.dataset.final = 'true';
      $('status').textContent = 'done in ' + seconds(d.sinceChangeMs) + ' (' + d.passes + ' passes, ' + d.cause + ')';
    } else {
      img.dataset.final = 'false';
      $('status').textContent = 'rendering pass ' + (d.pass + 2) + '/' + d.passes;
    }
  }

  const events = new EventSource('events');
  events.addEventListener('settings', (e) => showSettings(JSON.parse(e.data)));
  events.addEventListener('scene', (e) => showScene(JSON.parse(e.data)));
  events.addEventListener('frame', (e) => showFrame(JSON.parse(e.data)));
  events.onerror = () => { $('status').textContent = 'the preview is not answering (stopped?); trying again'; };

  for (const f of fields) $(f).addEventListener('input', () => { dirty = true; });

  $('controls').addEventListener('submit', async (e) => {
    e.preventDefault();
    const form = new URLSearchParams();
    for (const f of fields) form.set(f, $(f).value);
    const r = await fetch('settings', { method: 'POST', body: form });
    const d = await r.json();
    const err = $('controls-error');
    if (d.ok) {
      dirty = false;
      err.hidden = true;
    } else {
      err.textContent = d.message;
      err.hidden = false;
    }
  });
  $('sampler').addEventListener('change', () => $('controls').requestSubmit());

  $('saving').addEventListener('submit', async (e) => {
    e.preventDefault();
    const out = $('save-result');
    out.textContent = 'saving…';
    out.className = '';
    const r = await fetch('save', { method: 'POST', body: new URLSearchParams({ output: $('output').value }) });
    const d = await r.json();
    out.textContent = d.message;
    out.className = d.ok ? 'good' : 'bad';
    $('command').textContent = d.command;
    body.dataset.saved = d.ok ? 'ok' : 'failed';
  });
})();

// harness/src/page_io.js: what the pages of shadebook's browser engines share (page_host.cpp
// evaluates it before webgl_page.js or webgpu_page.js): base64 of float bytes, and the input
// floats the engine hands the page as a file on its file input (read as a Blob: megabytes through
// the DevTools protocol's JSON cost seconds), kept per function, since the same inputs run in
// every session.
'use strict';
(() => {
  const fromBase64 = (text) => {
    if (Uint8Array.fromBase64) return Uint8Array.fromBase64(text);
    const bin = atob(text);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
    return out;
  };
  const toBase64 = (bytes) => {
    if (bytes.toBase64) return bytes.toBase64();
    let bin = '';
    for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(bin);
  };
  const floats = (text) => {
    const b = fromBase64(text);
    return new Float32Array(b.buffer, b.byteOffset, b.byteLength / 4);
  };

  // The input floats of the functions run so far, by the engine's key, across contexts.
  const inputs = new Map();
  let inputBytes = 0;
  const kInputCache = 512 * 1024 * 1024;
  const file = document.createElement('input');
  file.type = 'file';
  file.id = 'sb-inputs';
  document.documentElement.appendChild(file);
  // The floats of `key`: kept, or the file the engine set for it, or null (then it sets it).
  const texelsOf = async (key) => {
    let t = inputs.get(key);
    if (t) return t;
    if (!file.files.length || file.files[0].name !== key + '.bin') return null;
    t = new Float32Array(await file.files[0].arrayBuffer());
    if (inputBytes + t.byteLength > kInputCache) {
      inputs.clear();
      inputBytes = 0;
    }
    inputs.set(key, t);
    inputBytes += t.byteLength;
    return t;
  };
  const has = (key) => inputs.has(key);

  // Where a run's time goes (ms), for the engine's Timings: decoding the inputs, uploading them,
  // drawing or dispatching, reading back (which waits for the GPU), encoding the results.
  // lap(k) adds the time since the last lap to ms[k].
  const stopwatch = () => {
    const ms = {decode: 0, upload: 0, draw: 0, read: 0, encode: 0};
    let t0 = performance.now();
    const lap = (k) => {
      const t = performance.now();
      ms[k] += t - t0;
      t0 = t;
    };
    return {ms, lap};
  };

  globalThis.sbPageIo = {fromBase64, toBase64, floats, texelsOf, has, stopwatch};
})();

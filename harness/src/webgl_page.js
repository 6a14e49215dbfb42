// harness/src/webgl_page.js: the page side of shadebook's webgl engine (harness/src/webgl_engine.cpp).
//
// The engine evaluates this once per page (after page_io.js), then drives it with sbHarness.open /
// program / run. The page only compiles, uploads, draws and reads back: every kernel text, the
// input texels (in the harness's layout, staging.hpp), the triangle and the points come from C++.
// The texels come as a file (page_io.js); the results go back as the bytes of the floats read
// (base64), compacted to each sample's output floats, so every float keeps its bits.
'use strict';
(() => {
  const {toBase64, floats, texelsOf, has, stopwatch} = globalThis.sbPageIo;  // page_io.js

  let h = null;  // the open context and what it holds

  const check = (step) => {
    const gl = h.gl;
    if (gl.isContextLost()) throw new Error(step + ': the WebGL context was lost');
    const e = gl.getError();
    if (e !== gl.NO_ERROR) throw new Error(step + ': GL error 0x' + e.toString(16));
  };

  const floatTexture = (gl, w, rows, data) => {
    const v2 = h.version === 2;
    gl.texImage2D(gl.TEXTURE_2D, 0, v2 ? gl.RGBA32F : gl.RGBA, w, rows, 0, gl.RGBA, gl.FLOAT, data);
  };

  const close = () => {
    if (!h) return;
    const lose = h.gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    h = null;
  };

  // A WebGL 1 or 2 context with float textures and float render targets (what the harness's RGBA32F
  // inputs and results need), its textures, framebuffers and vertices.
  const open = (spec) => {
    close();
    const canvas = document.createElement('canvas');
    canvas.width = spec.width;
    canvas.height = spec.height;
    const attrs = {alpha: true, depth: false, stencil: false, antialias: false, premultipliedAlpha: false,
                   preserveDrawingBuffer: false};
    const gl = canvas.getContext(spec.version === 2 ? 'webgl2' : 'webgl', attrs);
    if (!gl) throw new Error('the browser makes no WebGL ' + spec.version + ' context');
    const need = spec.version === 2 ? ['EXT_color_buffer_float']
                                    : ['OES_texture_float', 'WEBGL_color_buffer_float', 'WEBGL_draw_buffers'];
    const missing = need.filter((e) => !gl.getExtension(e));
    if (missing.length) throw new Error('WebGL ' + spec.version + ' offers no ' + missing.join(', '));
    h = {gl, version: spec.version, width: spec.width, height: spec.height, programs: new Map(), rows: 0,
         db: spec.version === 2 ? null : gl.getExtension('WEBGL_draw_buffers')};
    const dbg = gl.getExtension('WEBGL_debug_renderer_info');
    const tex = () => {
      const t = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, t);
      for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
      for (const p of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T]) gl.texParameteri(gl.TEXTURE_2D, p, gl.CLAMP_TO_EDGE);
      return t;
    };
    h.input = tex();
    h.targets = [];
    h.readers = [];  // one framebuffer per target, to read it back (WebGL 1 has no readBuffer)
    for (let i = 0; i < 4; ++i) {
      const t = tex();
      floatTexture(gl, spec.width, spec.height, null);
      h.targets.push(t);
      const f = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, f);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0);
      const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error('a float render target is incomplete (0x' + status.toString(16) + ')');
      h.readers.push(f);
    }
    h.fbo = gl.createFramebuffer();
    const buffer = (text) => {
      const b = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.bufferData(gl.ARRAY_BUFFER, floats(text), gl.STATIC_DRAW);
      return b;
    };
    h.triangle = buffer(spec.triangle);
    h.points = buffer(spec.points);
    if (spec.version === 2) h.feedback = gl.createBuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.disable(gl.BLEND);
    gl.disable(gl.DITHER);
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
    check('setting up the context');
    return {
      renderer: dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
      version: gl.getParameter(gl.VERSION),
      glsl: gl.getParameter(gl.SHADING_LANGUAGE_VERSION),
      extensions: gl.getSupportedExtensions().join(' '),
    };
  };

  // Compiles and links one pass's program; on failure, which shader (or the link) and its log.
  const program = (spec) => {
    const gl = h.gl;
    if (h.programs.has(spec.key)) return {ok: true};
    const shader = (type, text) => {
      const s = gl.createShader(type);
      gl.shaderSource(s, text);
      gl.compileShader(s);
      return s;
    };
    const vs = shader(gl.VERTEX_SHADER, spec.vertex), fs = shader(gl.FRAGMENT_SHADER, spec.fragment);
    for (const [s, name] of [[vs, 'vertex'], [fs, 'fragment']])
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
        const log = gl.getShaderInfoLog(s) || '(no log)';
        gl.deleteShader(vs);
        gl.deleteShader(fs);
        if (gl.isContextLost()) throw new Error('the WebGL context was lost while compiling');
        return {ok: false, shader: name, log};
      }
    const p = gl.createProgram();
    gl.attachShader(p, vs);
    gl.attachShader(p, fs);
    spec.attributes.forEach((a, i) => gl.bindAttribLocation(p, i, a));
    if (spec.captured.length) gl.transformFeedbackVaryings(p, spec.captured, gl.INTERLEAVED_ATTRIBS);
    gl.linkProgram(p);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(p) || '(no log)';
      gl.deleteProgram(p);
      return {ok: false, shader: 'link', log};
    }
    h.programs.set(spec.key, {p, input: gl.getUniformLocation(p, 'sb_harness_in'), base: gl.getUniformLocation(p, 'sb_harness_base')});
    check('linking ' + spec.key);
    return {ok: true};
  };

  // Every batch of one function: the input texels, each pass's draw and its chunks read back.
  const run = async (spec) => {
    const gl = h.gl, W = h.width, H = h.height, v2 = h.version === 2;
    const {ms, lap} = stopwatch();
    const texels = await texelsOf(spec.inputs);
    if (!texels) return {need_inputs: true};
    lap('decode');
    const inRows = H * spec.in_chunks, of = spec.out_floats;
    let total = 0;
    for (const b of spec.batches) total += b.n;
    // Each sample's output floats, in sample order (the layout's own: staging.hpp's unpacking).
    const out = new Float32Array(total * of);
    const tmp = new Float32Array(Math.max(W * H, 1) * 4 * Math.max(spec.out_chunks, 1));
    let base = 0, from = 0;
    for (const b of spec.batches) {
      // The inputs: the texture's first b.rows * in_chunks rows (a sample's chunks on adjacent
      // rows: staging.hpp). A short batch uploads only those; what lies above them is never
      // fetched for a sample whose result is kept.
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, h.input);
      if (h.rows !== inRows) {
        floatTexture(gl, W, inRows, null);
        h.rows = inRows;
      }
      const n = b.rows * spec.in_chunks * W * 4;
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, W, b.rows * spec.in_chunks, gl.RGBA, gl.FLOAT, texels.subarray(from, from + n));
      from += n;
      check('uploading the inputs');
      lap('upload');
      if (spec.capture === 'feedback') {
        const prog = h.programs.get(spec.programs[0]);
        const n = b.n * spec.out_chunks * 4;
        gl.useProgram(prog.p);
        gl.uniform1i(prog.input, 0);
        gl.uniform1i(prog.base, 0);
        gl.bindBuffer(gl.ARRAY_BUFFER, null);
        gl.disableVertexAttribArray(0);
        gl.disableVertexAttribArray(1);
        gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, h.feedback);
        gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, n * 4, gl.STREAM_READ);
        gl.enable(gl.RASTERIZER_DISCARD);
        gl.beginTransformFeedback(gl.POINTS);
        gl.drawArrays(gl.POINTS, 0, b.n);
        gl.endTransformFeedback();
        gl.disable(gl.RASTERIZER_DISCARD);
        lap('draw');
        gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
        gl.bindBuffer(gl.COPY_READ_BUFFER, h.feedback);
        gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, tmp.subarray(0, n));
        gl.bindBuffer(gl.COPY_READ_BUFFER, null);
        check('drawing with transform feedback');
        // Sample s's results: its first `of` floats of out_chunks vec4s.
        const stride = spec.out_chunks * 4;
        for (let s = 0; s < b.n; ++s) out.set(tmp.subarray(s * stride, s * stride + of), (base + s) * of);
        base += b.n;
        lap('read');
        continue;
      }
      spec.passes.forEach((pass, k) => {
        const prog = h.programs.get(spec.programs[k]);
        gl.useProgram(prog.p);
        if (prog.input) gl.uniform1i(prog.input, 0);
        gl.bindFramebuffer(gl.FRAMEBUFFER, h.fbo);
        const first = v2 ? gl.COLOR_ATTACHMENT0 : h.db.COLOR_ATTACHMENT0_WEBGL;
        const bufs = [];
        for (let i = 0; i < 4; ++i) {
          gl.framebufferTexture2D(gl.FRAMEBUFFER, first + i, gl.TEXTURE_2D, i < pass.chunks ? h.targets[i] : null, 0);
          if (i < pass.chunks) bufs.push(first + i);
        }
        if (v2) gl.drawBuffers(bufs);
        else h.db.drawBuffersWEBGL(bufs);
        const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
        if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error('the float framebuffer is incomplete (0x' + status.toString(16) + ')');
        check('attaching the render targets');
        if (spec.points) {
          // One point per sample, on its pixel: clip-space position, then the texel it fetches.
          gl.bindBuffer(gl.ARRAY_BUFFER, h.points);
          gl.enableVertexAttribArray(0);
          gl.enableVertexAttribArray(1);
          gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 16, 0);
          gl.vertexAttribPointer(1, 2, gl.FLOAT, false, 16, 8);
          gl.viewport(0, 0, W, H);
          gl.drawArrays(gl.POINTS, 0, b.n);
        } else {
          gl.bindBuffer(gl.ARRAY_BUFFER, h.triangle);
          gl.enableVertexAttribArray(0);
          gl.disableVertexAttribArray(1);
          gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 8, 0);
          gl.viewport(0, 0, W, b.rows);  // the triangle covers these rows; gl_FragCoord is unchanged
          gl.drawArrays(gl.TRIANGLES, 0, 3);
        }
        check('drawing');
        lap('draw');
        for (let i = 0; i < pass.chunks; ++i) {
          gl.bindFramebuffer(gl.FRAMEBUFFER, h.readers[i]);
          gl.readPixels(0, 0, W, b.rows, gl.RGBA, gl.FLOAT, tmp.subarray(0, b.rows * W * 4));
          // Chunk c of sample s is texel s of its target: its floats that are outputs.
          const c = pass.first + i, lanes = Math.min(4, of - 4 * c);
          for (let s = 0; s < b.n; ++s)
            for (let k = 0; k < lanes; ++k) out[(base + s) * of + 4 * c + k] = tmp[s * 4 + k];
        }
        check('reading back the results');
        lap('read');
      });
      base += b.n;
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    const data = toBase64(new Uint8Array(out.buffer));
    lap('encode');
    return {data, ms};
  };

  globalThis.sbHarness = {open, program, run, close, has};
})();

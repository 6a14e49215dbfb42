// harness/src/webgpu_page.js: the page side of shadebook's webgpu engine (harness/src/webgpu_engine.cpp).
//
// The engine evaluates this once per page (after page_io.js), then drives it with sbGpu.open /
// program / run. The page only compiles, uploads, dispatches or draws and reads back: every kernel
// text (the WGSL export and its wrapper, wgsl_kernel.hpp) and the input floats (each sample's
// chunks, staging.hpp's buffer layout) come from C++; the results go back as the bytes of the
// output buffer (base64), every float with its bits.
//
// One device per page: SwiftShader's fallback adapter gives one device, so a new adapter is asked
// for each time. Compile messages (Tint's, getCompilationInfo) and validation errors (error scopes)
// go back to the engine as data, which maps them to the library's file and line. A device that is
// lost, or a kernel that never finishes, is the engine's to handle: it kills the browser, and never
// asks a hung device to destroy() itself.
'use strict';
(() => {
  const {toBase64, texelsOf, has, stopwatch} = globalThis.sbPageIo;  // page_io.js
  let g = null;  // the device and what it holds

  // The harness's vertex shader of the fragment stage: one triangle over the viewport.
  const kVertex = `@vertex
fn sb_harness_vertex(@builtin(vertex_index) i: u32) -> @builtin(position) vec4f {
    let p = array(vec2f(-1.0, -1.0), vec2f(3.0, -1.0), vec2f(-1.0, 3.0));
    return vec4f(p[i], 0.0, 1.0);
}
`;

  const open = async () => {
    if (g && !g.lost) return g.info;
    if (!navigator.gpu)
      throw new Error('navigator.gpu is undefined: the browser runs without WebGPU (it needs --enable-unsafe-webgpu ' +
                      '--enable-features=Vulkan, and --use-angle=swiftshader --enable-unsafe-swiftshader without a GPU)');
    const adapter = await navigator.gpu.requestAdapter({forceFallbackAdapter: true});
    if (!adapter)
      throw new Error('navigator.gpu.requestAdapter({forceFallbackAdapter: true}) gave no adapter: the browser runs ' +
                      'without WebGPU on SwiftShader, which needs --enable-unsafe-webgpu --enable-features=Vulkan ' +
                      '(and --use-angle=swiftshader --enable-unsafe-swiftshader)');
    const info = adapter.info || {};
    // What the kernels need past the defaults: the largest storage buffers the adapter offers.
    const want = ['maxStorageBufferBindingSize', 'maxBufferSize'];
    const requiredLimits = {};
    for (const k of want) requiredLimits[k] = adapter.limits[k];
    const device = await adapter.requestDevice({requiredLimits});
    g = {device, lost: null, pipelines: new Map(), uncaptured: []};
    const mine = g;
    device.lost.then((i) => { mine.lost = i.message || i.reason || 'lost'; });
    device.onuncapturederror = (e) => { mine.uncaptured.push(e.error.message); };
    const stage = GPUShaderStage.COMPUTE | GPUShaderStage.FRAGMENT;
    g.layout = device.createBindGroupLayout({entries: [
      {binding: 0, visibility: stage, buffer: {type: 'read-only-storage'}},
      {binding: 1, visibility: stage, buffer: {type: 'storage'}},
      {binding: 2, visibility: stage, buffer: {type: 'uniform'}},
    ]});
    g.pipelineLayout = device.createPipelineLayout({bindGroupLayouts: [g.layout]});
    g.vertex = device.createShaderModule({code: kVertex});
    g.info = {vendor: info.vendor || '', architecture: info.architecture || '', device: info.device || '',
              description: info.description || '', fallback: !!info.isFallbackAdapter,
              limits: {maxStorageBufferBindingSize: device.limits.maxStorageBufferBindingSize,
                       maxColorAttachmentBytesPerSample: device.limits.maxColorAttachmentBytesPerSample,
                       maxTextureDimension2D: device.limits.maxTextureDimension2D},
              features: [...adapter.features]};
    return g.info;
  };

  const alive = () => {
    if (!g) throw new Error('no device: sbGpu.open() first');
    if (g.lost) throw new Error('the WebGPU device was lost: ' + g.lost);
  };

  // Compiles one kernel (module and pipeline); on failure Tint's messages and the validation error.
  const program = async (spec) => {
    alive();
    if (g.pipelines.has(spec.key)) return {ok: true, messages: []};
    const d = g.device;
    d.pushErrorScope('validation');
    const module = d.createShaderModule({code: spec.code});
    const info = await module.getCompilationInfo();
    const messages = info.messages.map((m) => ({type: m.type, line: m.lineNum, column: m.linePos, text: m.message}));
    let pipeline = null, failure = '';
    if (!messages.some((m) => m.type === 'error')) {
      try {
        pipeline = spec.stage === 'comp'
          ? await d.createComputePipelineAsync({layout: g.pipelineLayout, compute: {module, entryPoint: 'sb_harness_main'}})
          : await d.createRenderPipelineAsync({
              layout: g.pipelineLayout,
              vertex: {module: g.vertex, entryPoint: 'sb_harness_vertex'},
              fragment: {module, entryPoint: 'sb_harness_main', targets: [{format: 'r8unorm'}]},
              primitive: {topology: 'triangle-list'}});
      } catch (e) {
        failure = e.message || String(e);
      }
    }
    const scope = await d.popErrorScope();
    if (scope) failure = failure ? failure + '\n' + scope.message : scope.message;
    if (!pipeline) return {ok: false, messages, failure};
    g.pipelines.set(spec.key, pipeline);
    return {ok: true, messages};
  };

  // One function's samples: its inputs in a storage buffer, one dispatch or draw, the outputs read.
  const run = async (spec) => {
    alive();
    const {ms, lap} = stopwatch();
    const inputs = await texelsOf(spec.inputs);
    if (!inputs) return {need_inputs: true};
    lap('decode');
    const d = g.device, pipeline = g.pipelines.get(spec.program);
    if (!pipeline) throw new Error('no pipeline ' + spec.program);
    d.pushErrorScope('out-of-memory');
    d.pushErrorScope('validation');
    const buffer = (size, usage) => d.createBuffer({size: Math.max(16, size), usage});
    const U = GPUBufferUsage;
    const inBuf = buffer(inputs.byteLength, U.STORAGE | U.COPY_DST);
    d.queue.writeBuffer(inBuf, 0, inputs);
    const outBytes = spec.count * spec.out_chunks * 16;
    const outBuf = buffer(outBytes, U.STORAGE | U.COPY_SRC);
    const readBuf = buffer(outBytes, U.MAP_READ | U.COPY_DST);
    const params = buffer(16, U.UNIFORM | U.COPY_DST);
    d.queue.writeBuffer(params, 0, new Uint32Array([spec.count, spec.width, 0, 0]));
    const bind = d.createBindGroup({layout: g.layout, entries: [
      {binding: 0, resource: {buffer: inBuf}}, {binding: 1, resource: {buffer: outBuf}}, {binding: 2, resource: {buffer: params}}]});
    lap('upload');
    const enc = d.createCommandEncoder();
    let target = null;
    if (spec.stage === 'comp') {
      const pass = enc.beginComputePass();
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, bind);
      pass.dispatchWorkgroups(Math.ceil(spec.count / spec.group));
      pass.end();
    } else {
      // One fragment per sample: the grid's width, as many rows as the samples fill.
      const rows = Math.max(1, Math.ceil(spec.count / spec.width));
      target = d.createTexture({size: [spec.width, rows], format: 'r8unorm', usage: GPUTextureUsage.RENDER_ATTACHMENT});
      const pass = enc.beginRenderPass({colorAttachments: [{view: target.createView(), loadOp: 'clear', storeOp: 'discard',
                                                             clearValue: [0, 0, 0, 0]}]});
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, bind);
      pass.draw(3);
      pass.end();
    }
    enc.copyBufferToBuffer(outBuf, 0, readBuf, 0, Math.max(16, outBytes));
    d.queue.submit([enc.finish()]);
    const validation = await d.popErrorScope();
    const memory = await d.popErrorScope();
    if (validation || memory) {
      for (const b of [inBuf, outBuf, readBuf, params]) b.destroy();
      throw new Error('WebGPU ' + (validation ? 'validation' : 'out-of-memory') + ' error: ' + (validation || memory).message);
    }
    await readBuf.mapAsync(GPUMapMode.READ);  // a kernel that never ends never resolves: the engine's timeout
    lap('draw');
    const bytes = new Uint8Array(readBuf.getMappedRange(0, Math.max(16, outBytes)).slice(0, outBytes));
    readBuf.unmap();
    for (const b of [inBuf, outBuf, readBuf, params]) b.destroy();
    if (target) target.destroy();
    lap('read');
    const data = toBase64(bytes);
    lap('encode');
    if (g.lost) throw new Error('the WebGPU device was lost: ' + g.lost);
    return {data, ms, uncaptured: g.uncaptured.splice(0)};
  };

  globalThis.sbGpu = {open, program, run, has};
})();

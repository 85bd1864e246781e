// The benchmark's code that runs inside a site page (passed to page.evaluate, so each function is
// self-contained): the bare program (the program object the widget's last frame drew with, in its own
// context, with that frame's uniforms, textures and buffer size; one more for each linked figure an input
// also redraws, in that figure's context), and the timed frames, each after two settling animation frames
// (so the last frame's paint and raster are done), timed from a marker callback to a one-texel readback:
// the widget's after a real input on a knob, the widget's forced with no input, the bare program's, every
// bare program's, the bare program's in the frame after an input or after a forced frame (what their
// paint leaves to the next frame), and the bare program's after the knob moved with the widget deaf to it
// (what the browser's own handling of the moved knob costs).
export type UniformSnapshot = { name: string; type: number; value: number[] };
/** figure: the widget's index among the page's figures, in whose context the bare program runs; linked: one more, for a linked figure. */
export type BareRequest = { vertex: string; fragment: string; uniforms: UniformSnapshot[]; width: number; height: number; linked: boolean; figure: number };
/**
 * 'bare-linked' draws the widget's bare program and every linked figure's, as an input that redraws them all; 'bare-again'
 * is a bare frame timed as a kind of its own, so the bare frame against itself shows what the timing's noise alone reads;
 * 'knob-alone' moves the knob as 'input' does with the event kept from the widget, then draws what 'bare-linked' draws.
 */
export type FrameKind = 'input' | 'forced' | 'bare' | 'bare-again' | 'bare-linked' | 'after-input' | 'after-forced' | 'knob-alone';
/** One timed frame: the input handler's ms (0 without input), the frame's ms (the handler's plus those
 * from its first animation-frame callback to the readback's return), the ms up to the first draw call,
 * whether the widget's drawing buffer had the bare program's size and its context was lost by the frame's end, and the other figures that drew in the frame
 * (a linked figure redraws with the one whose knob moved), and paintedMs: the handler's plus those from the marker to the end of
 * the frame's rendering update on the main thread (style, layout, paint, a 2D canvas's raster), seen by a message posted at the readback.
 * queuedMs: from the handler's return (or where it would have run) to a timer queued there, which runs after the tasks and promises
 * the handler queued, when they all ran before the frame began: the work the frame waited for beyond the handler, with the timer's own
 * latency (widgets.ts takes the forced frames' as that); null when the frame began first. */
export type FrameSample = { handlerMs: number; frameMs: number; paintedMs: number; beforeDrawMs: number; drew: boolean; sameSize: boolean; lost: boolean; othersDrawn: string[]; queuedMs: number | null };

export type BenchWindow = Window & {
    /** The widget's own bare program first, then the linked figures': each in its figure's context, with the textures it samples and its buffer size. */
    benchBare?: { gl: WebGL2RenderingContext; program: WebGLProgram; textures: [number, WebGLTexture | null][]; activeTexture: number; width: number; height: number; pixel: Uint8Array }[];
    benchKnob?: { figure: HTMLElement; redraw: () => void; input: HTMLInputElement | null; flip: boolean; framing: boolean; drawAt: number; othersDrawn: Set<string> };
    benchPress?: () => void;
    /** The same press with its event stopped at the figure before any of the widget's listeners; returns what moves the knob back, unheard. */
    benchPressAlone?: () => () => void;
    /** The widget's second pictures with programs of their own (the look-at camera's outside view): their contexts, and how they paint their last shapes again. */
    benchCompanions?: { gl: WebGL2RenderingContext; repaint: () => void; pixel: Uint8Array }[];
    /** The program each figure (by index among the page's figures) last drew its frame with, noted when it is prepared. */
    benchPrograms?: Map<number, WebGLProgram>;
};

/**
 * The bare frame of a figure: the program object its own frame last drew with, in its own context, on
 * its own canvas, with the uniform values that frame set and the textures it left on the samplers' units,
 * so that only the widget's own work tells its frames from the bare ones (a program compiled again from the
 * same source, in a canvas of its own or in the widget's context, read up to 15 % apart from its widget, in
 * either direction, from run to run). The composed source is also compiled once more, to time compile and
 * link; returns those ms.
 */
export function installBare(request: BareRequest): number {
    const w = window as BenchWindow;
    if (!request.linked) w.benchBare = [];
    const canvas = document.querySelectorAll('figure[data-widget]')[request.figure].querySelector('canvas')!;
    const gl = canvas.getContext('webgl2')!; // the widget's context: a canvas answers with the one it has
    const program = w.benchPrograms?.get(request.figure);
    if (!program) throw new Error(`figure ${request.figure}: no program was noted after its frame`);
    const compile = (fragment: string) => {
        const compiled = gl.createProgram();
        for (const [type, source] of [[gl.VERTEX_SHADER, request.vertex], [gl.FRAGMENT_SHADER, fragment]] as const) {
            const shader = gl.createShader(type)!;
            gl.shaderSource(shader, source);
            gl.compileShader(shader);
            gl.attachShader(compiled, shader);
            gl.deleteShader(shader);
        }
        gl.linkProgram(compiled);
        if (!gl.getProgramParameter(compiled, gl.LINK_STATUS)) throw new Error(`link failed: ${gl.getProgramInfoLog(compiled)}`);
        return compiled;
    };
    // A comment unique to this run keeps any program cache from answering for the driver.
    const start = performance.now();
    gl.deleteProgram(compile(`${request.fragment}// compile ${Math.random()}\n`));
    const compileMs = performance.now() - start;
    // The textures the widget's frame left on the samplers' units: every bare frame binds them again, as the widget may bind others between.
    const activeBefore = gl.getParameter(gl.ACTIVE_TEXTURE) as number;
    const samplers: number[] = [gl.SAMPLER_2D, gl.INT_SAMPLER_2D, gl.UNSIGNED_INT_SAMPLER_2D];
    const textures = request.uniforms.filter((u) => samplers.includes(u.type)).map(({ value: [unit] }): [number, WebGLTexture | null] => {
        gl.activeTexture(gl.TEXTURE0 + unit);
        return [unit, gl.getParameter(gl.TEXTURE_BINDING_2D) as WebGLTexture | null];
    });
    gl.activeTexture(activeBefore);
    w.benchBare!.push({ gl, program, textures, activeTexture: activeBefore, width: request.width, height: request.height, pixel: new Uint8Array(4) });
    return compileMs;
}

/**
 * Finds the widget's companion pictures: a part with a canvas of its own, beside the picture, drawn by a
 * WebGL2 program of its own and able to repaint what it last painted (the look-at camera's outside view,
 * widgets/parts/outside-view.ts). Their programs are the widget's too: every bare frame repaints them with
 * their last shapes (the draw calls, not the JavaScript that made the shapes), and every frame, the widget's
 * and the bare, reads each back. Returns their canvases' class names.
 */
export function installCompanions(figure: HTMLElement): string[] {
    const w = window as BenchWindow;
    const picture = figure.querySelector('canvas');
    const widget = window.signedDistance.widgets.get(figure) as unknown as Record<string, unknown>;
    const parts = Object.values(widget).filter((part): part is { canvas: HTMLCanvasElement; repaint: () => void } => {
        const candidate = part as { canvas?: unknown; repaint?: unknown } | null;
        return typeof candidate === 'object' && candidate !== null && candidate.canvas instanceof HTMLCanvasElement && candidate.canvas !== picture && typeof candidate.repaint === 'function';
    });
    // A canvas that already has a WebGL2 context answers with it; one with a 2D context answers null.
    const drawn = parts.flatMap((part) => {
        const gl = part.canvas.getContext('webgl2');
        return gl ? [{ gl, repaint: () => part.repaint(), pixel: new Uint8Array(4), name: part.canvas.className }] : [];
    });
    w.benchCompanions = drawn;
    return drawn.map(({ name }) => name);
}

/**
 * Picks the knob the timed frames move: the figure's first slider whose change leaves the composed
 * source alone (a uniform, so every frame runs the program the bare frame replays), else its first
 * slider, else its first radio group, else none (the frames then press an arrow key on the canvas).
 * Also notes when the widget's first draw call of a frame comes.
 */
export function installKnob(figure: HTMLElement): string {
    const w = window as BenchWindow;
    const widget = window.signedDistance.widgets.get(figure)!;
    const sliders = [...figure.querySelectorAll<HTMLInputElement>('input[type=range]')];
    const nudge = (input: HTMLInputElement, up: boolean) => {
        if (up) input.stepUp(); else input.stepDown();
        input.dispatchEvent(new Event('input', { bubbles: true }));
    };
    let chosen: HTMLInputElement | null = sliders[0] ?? null;
    for (const input of sliders) {
        const before = widget.source?.source;
        const value = input.value;
        nudge(input, value === input.max ? false : true);
        widget.snapshot(() => undefined);
        const same = widget.source?.source === before;
        input.value = value;
        input.dispatchEvent(new Event('input', { bubbles: true }));
        widget.snapshot(() => undefined);
        if (same) { chosen = input; break; }
    }
    const radios = [...figure.querySelectorAll<HTMLInputElement>('input[type=radio]')];
    const group = chosen ? [] : radios.filter((radio) => radio.name === radios[0].name);
    const knob = { figure, redraw: () => widget.invalidate(), input: chosen, flip: chosen !== null && chosen.value === chosen.max, framing: false, drawAt: 0, othersDrawn: new Set<string>() };
    // Every live widget context of the page notes its draws: the first draw of the timed widget, and
    // which other figures drew. A context is taken from its widget (\`life.live\`, private in TypeScript), so none is made here.
    for (const [other, candidate] of window.signedDistance.widgets) {
        const gl = (candidate as unknown as { life?: { live: WebGL2RenderingContext | null } }).life?.live as (WebGL2RenderingContext & { benchHooked?: boolean }) | null | undefined;
        if (!gl || gl.benchHooked) continue;
        for (const name of ['drawArrays', 'drawElements'] as const) {
            const original = gl[name].bind(gl) as (...args: unknown[]) => void;
            (gl as unknown as Record<string, unknown>)[name] = (...args: unknown[]) => {
                const timed = w.benchKnob;
                // The first draw of the timed frame, not one the handler made (a readback) before the frame began.
                if (timed && timed.framing && timed.figure === other && timed.drawAt === 0) timed.drawAt = performance.now();
                if (timed && timed.figure !== other) timed.othersDrawn.add(other.dataset.widget ?? '?');
                original(...args);
            };
        }
        gl.benchHooked = true;
    }
    w.benchKnob = knob;
    // The reader's input: the slider one step up or down (alternately), or an arrow key on the canvas.
    w.benchPress = () => {
        knob.flip = !knob.flip;
        if (knob.input) {
            if (knob.flip) knob.input.stepDown(); else knob.input.stepUp();
            knob.input.dispatchEvent(new Event('input', { bubbles: true }));
        } else if (group.length > 1) {
            const radio = group[knob.flip ? 1 : 0];
            radio.checked = true;
            radio.dispatchEvent(new Event('change', { bubbles: true }));
        } else {
            const key = knob.flip ? 'ArrowLeft' : 'ArrowRight';
            figure.querySelector('canvas')!.dispatchEvent(new KeyboardEvent('keydown', { key, bubbles: true }));
        }
    };
    // The event is stopped on its way down, at the figure: no listener of the widget hears it, and the
    // knob is put back unheard after the frame (the press alternates, so the next one starts from there).
    w.benchPressAlone = () => {
        const stop = (event: Event) => event.stopPropagation();
        const types = ['input', 'change', 'keydown'];
        for (const type of types) figure.addEventListener(type, stop, { capture: true });
        const checked = group.find((radio) => radio.checked) ?? null;
        try {
            w.benchPress!();
        } finally {
            for (const type of types) figure.removeEventListener(type, stop, { capture: true });
        }
        const steppedDown = knob.flip;
        return () => {
            knob.flip = !knob.flip;
            if (knob.input) {
                if (steppedDown) knob.input.stepUp(); else knob.input.stepDown();
            } else if (checked) checked.checked = true;
        };
    };
    if (chosen) return chosen.getAttribute('aria-label') ?? (chosen.name || 'a slider');
    return group.length > 1 ? `the radio buttons ${group[0].value} and ${group[1].value}` : 'arrow keys on the canvas';
}

/**
 * One timed frame of this kind. A reader's input arrives in a task between frames: the knob moves
 * there (its handler timed), after a marker animation-frame callback was registered, so in the next
 * frame the marker starts the clock, the widget draws, and a callback registered after the
 * handler reads one texel back. 'forced' asks the widget for a frame with no
 * input; 'bare' draws the bare program instead, 'bare-linked' every bare program; 'after-input' and 'after-forced' move the knob (or
 * not), let the widget draw, and time a bare frame in the frame after.
 */
export async function timedFrame(which: FrameKind): Promise<FrameSample> {
    const w = window as BenchWindow;
    const knob = w.benchKnob!;
    const bares = w.benchBare!;
    const bare = bares[0];
    const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
    await nextFrame();
    await nextFrame();
    await new Promise((resolve) => setTimeout(resolve, 0));
    if (which === 'after-input' || which === 'after-forced') {
        if (which === 'after-input') w.benchPress!(); else knob.redraw();
        await nextFrame();
    }
    let start = 0;
    knob.framing = false;
    requestAnimationFrame(() => {
        start = performance.now();
        knob.framing = true;
    });
    knob.drawAt = 0;
    knob.othersDrawn.clear();
    let handlerMs = 0;
    let putBack = () => {};
    if (which === 'input' || which === 'knob-alone') {
        const before = performance.now();
        if (which === 'input') w.benchPress!(); else putBack = w.benchPressAlone!();
        handlerMs = performance.now() - before;
    } else if (which === 'forced') knob.redraw();
    // A handler may leave work to a later task (a timer, a promise): run before the frame, the frame waits for it.
    const queuedFrom = performance.now();
    let queuedMs: number | null = null;
    setTimeout(() => {
        if (start === 0) queuedMs = performance.now() - queuedFrom;
    });
    const widgetDraws = which === 'input' || which === 'forced';
    return new Promise((resolve) => requestAnimationFrame(() => {
        let drawAt = knob.drawAt;
        let sameSize = true;
        const companions = w.benchCompanions ?? [];
        if (!widgetDraws) {
            drawAt = performance.now();
            const drawn = which === 'bare-linked' || which === 'knob-alone' ? bares : [bare]; // bares holds linked figures' only when there are some
            for (const { gl, program, textures, activeTexture, width, height } of drawn) {
                // What the widget's own frame sets too: the canvas's buffer, the viewport, the program and its textures,
                // and the unit the widget left active (it may bind on it later).
                gl.bindFramebuffer(gl.FRAMEBUFFER, null);
                gl.viewport(0, 0, width, height);
                gl.useProgram(program);
                for (const [unit, texture] of textures) {
                    gl.activeTexture(gl.TEXTURE0 + unit);
                    gl.bindTexture(gl.TEXTURE_2D, texture);
                }
                gl.activeTexture(activeTexture);
                gl.drawArrays(gl.TRIANGLES, 0, 3);
            }
            for (const { repaint } of companions) repaint();
            for (const { gl, pixel } of [...drawn, ...companions]) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        } else {
            const { gl } = bare; // the widget's own context
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, bare.pixel);
            for (const companion of companions) companion.gl.readPixels(0, 0, 1, 1, companion.gl.RGBA, companion.gl.UNSIGNED_BYTE, companion.pixel);
            sameSize = gl.drawingBufferWidth === bare.width && gl.drawingBufferHeight === bare.height;
        }
        const end = performance.now();
        const lost = bare.gl.isContextLost(); // a lost context draws nothing, and its drawing buffer reads 0 × 0
        const othersDrawn = [...knob.othersDrawn];
        // A message posted now runs once this frame's rendering update (its paint included) is done.
        const painted = new MessageChannel();
        painted.port1.onmessage = () => {
            painted.port1.close();
            putBack();
            // A knob that did not make the widget draw would time an empty frame: the sample says so.
            resolve({ handlerMs, frameMs: handlerMs + end - start, paintedMs: handlerMs + performance.now() - start, beforeDrawMs: handlerMs + (drawAt || end) - start, drew: drawAt > 0, sameSize, lost, othersDrawn, queuedMs });
        };
        painted.port2.postMessage(null);
    }));
}

// The widget pass's code that runs inside a site page (each function is passed to page.evaluate, so
// each is self-contained): the knob the timed frames move, the share of exhausted rays, and one
// timed frame: after two idle animation frames, from a marker animation-frame callback to a
// one-texel readback of every picture, either after a real input on the knob or drawing the bare
// programs that ./bare-frame.ts notes.
/** 'input': the knob moved between frames, as a reader's event comes, and the widget's frame; 'bare': every bare program drawn, no input. */
export type FrameKind = 'input' | 'bare';
/**
 * One timed frame. frameMs: the input handler's ms (0 for a bare frame) and those from the marker to the readback's return;
 * callbacksMs: from the marker to the readback's callback, the frame callbacks that ran before it (the widget's draw, a linked
 * figure's; their GL calls issued, not waited for). queuedMs: from the handler's return (or where it would have run) to a timer
 * queued there, which runs after the tasks and promises the handler queued, when they all ran before the frame began (null when
 * the frame began first): widgets.ts takes the bare frames' as the timer's own latency. drew: the widget made a draw call in the
 * frame; sameSize: its drawing buffer had the bare frame's size; lost: its context was lost by the frame's end; othersDrawn: the
 * other figures that drew in it (a linked figure redraws with the one whose knob moved).
 */
export type FrameSample = { handlerMs: number; frameMs: number; callbacksMs: number; queuedMs: number | null; drew: boolean; sameSize: boolean; lost: boolean; othersDrawn: string[] };
/** What the Node side learns of a figure when its bare program is noted (./bare-frame.ts). */
export type Prepared = { name: string; width: number; height: number };

type Picture = { gl: WebGL2RenderingContext; pixel: Uint8Array };
export type BenchWindow = Window & {
    /** The widget's own bare program first, then each linked figure's: its context, the textures it samples, the unit left active, its buffer size. */
    benchBare?: (Picture & { program: WebGLProgram; textures: [number, WebGLTexture | null][]; activeTexture: number; width: number; height: number })[];
    /** The widget's second pictures with programs of their own (the look-at camera's outside view), and how each paints its last shapes again. */
    benchSecondPictures?: (Picture & { repaint: () => void })[];
    benchKnob?: { figure: HTMLElement; input: HTMLInputElement | null; flip: boolean; framing: boolean; drawAt: number; othersDrawn: Set<string> };
    benchPress?: () => void;
};

/**
 * Picks the knob the timed frames move: the figure's first slider whose change leaves the composed source alone
 * (a uniform, so every frame runs the program the bare frame replays), else its first slider, else its first radio
 * group, else none (the frames then press an arrow key on the canvas). Every live widget context of the page notes
 * its draws: the timed widget's first in a frame, and which other figures drew. Returns the knob's name.
 */
export function installKnob(figure: HTMLElement): string {
    const w = window as BenchWindow;
    const widget = window.signedDistance.widgets.get(figure)!;
    const moved = (input: HTMLInputElement) => input.dispatchEvent(new Event('input', { bubbles: true }));
    let chosen: HTMLInputElement | null = null;
    for (const input of figure.querySelectorAll<HTMLInputElement>('input[type=range]')) {
        chosen ??= input;
        const [before, value] = [widget.source?.source, input.value];
        if (value === input.max) input.stepDown(); else input.stepUp();
        moved(input);
        widget.snapshot(() => undefined);
        const same = widget.source?.source === before;
        input.value = value;
        moved(input);
        widget.snapshot(() => undefined);
        if (same) { chosen = input; break; }
    }
    const radios = [...figure.querySelectorAll<HTMLInputElement>('input[type=radio]')];
    const group = chosen ? [] : radios.filter((radio) => radio.name === radios[0].name);
    const knob = { figure, input: chosen, flip: chosen !== null && chosen.value === chosen.max, framing: false, drawAt: 0, othersDrawn: new Set<string>() };
    // A context is taken from its widget (`life.live`, private in TypeScript), so none is made here.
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
    // The reader's input: the slider one step up or down (alternately), two radio buttons in turn, or an arrow key on the canvas.
    w.benchPress = () => {
        knob.flip = !knob.flip;
        if (knob.input) {
            if (knob.flip) knob.input.stepDown(); else knob.input.stepUp();
            moved(knob.input);
        } else if (group.length > 1) {
            const radio = group[knob.flip ? 1 : 0];
            radio.checked = true;
            radio.dispatchEvent(new Event('change', { bubbles: true }));
        } else {
            figure.querySelector('canvas')!.dispatchEvent(new KeyboardEvent('keydown', { key: knob.flip ? 'ArrowLeft' : 'ArrowRight', bubbles: true }));
        }
    };
    if (chosen) return chosen.getAttribute('aria-label') ?? (chosen.name || 'a slider');
    return group.length > 1 ? `the radio buttons ${group[0].value} and ${group[1].value}` : 'arrow keys on the canvas';
}

/** The share of out-of-steps rays in the widget's RAW_OUTPUT (t, steps, status) at its canvas's full size, as a still is drawn; null without one. */
export function exhaustedShare(node: HTMLElement): number | null {
    const widget = window.signedDistance.widgets.get(node)!;
    const canvas = node.querySelector('canvas')!;
    try {
        const raw = widget.renderPixels(Math.round(canvas.clientWidth * devicePixelRatio), Math.round(canvas.clientHeight * devicePixelRatio), { float: true, defines: { RAW_OUTPUT: true } }).data;
        let marched = 0;
        let exhausted = 0;
        for (let i = 0; i < raw.length; i += 4) {
            if (![1, 2, 3].includes(raw[i + 2]) || !Number.isInteger(raw[i + 1])) continue; // (t, steps, status) or not a march
            marched++;
            if (raw[i + 2] === 3) exhausted++;
        }
        return marched > 0 ? exhausted / marched : null;
    } catch {
        return null; // the widget has no RAW_OUTPUT variant
    }
}

/**
 * One timed frame of this kind. A reader's input arrives in a task between frames: the knob moves there (its
 * handler timed), after a marker animation-frame callback was registered, so in the next frame the marker starts
 * the clock, the widget draws, and a callback registered after the handler reads one texel of every picture back.
 * A bare frame draws every bare program and repaints the second pictures in that last callback instead.
 */
export async function timedFrame(which: FrameKind): Promise<FrameSample> {
    const w = window as BenchWindow;
    const knob = w.benchKnob!;
    const bares = w.benchBare!;
    const seconds = w.benchSecondPictures ?? [];
    const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
    await nextFrame();
    await nextFrame();
    await new Promise((resolve) => setTimeout(resolve, 0));
    let start = 0;
    knob.framing = false;
    requestAnimationFrame(() => {
        start = performance.now();
        knob.framing = true;
    });
    knob.drawAt = 0;
    knob.othersDrawn.clear();
    let handlerMs = 0;
    if (which === 'input') {
        const before = performance.now();
        w.benchPress!();
        handlerMs = performance.now() - before;
    }
    // A handler may leave work to a later task (a timer, a promise): run before the frame, the frame waits for it.
    const queuedFrom = performance.now();
    let queuedMs: number | null = null;
    setTimeout(() => {
        if (start === 0) queuedMs = performance.now() - queuedFrom;
    });
    return new Promise((resolve) => requestAnimationFrame(() => {
        const callbacksMs = performance.now() - start;
        if (which === 'bare') {
            // What the widget's own frame sets too: the canvas's buffer, the viewport, the program, its textures and the unit left active.
            for (const { gl, program, textures, activeTexture, width, height } of bares) {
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
            for (const { repaint } of seconds) repaint();
        }
        for (const { gl, pixel } of [...bares, ...seconds]) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        const end = performance.now();
        const own = bares[0];
        resolve({
            handlerMs, frameMs: handlerMs + end - start, callbacksMs, queuedMs, drew: which === 'bare' || knob.drawAt > 0,
            sameSize: own.gl.drawingBufferWidth === own.width && own.gl.drawingBufferHeight === own.height,
            lost: own.gl.isContextLost(), // a lost context draws nothing, and its drawing buffer reads 0 × 0
            othersDrawn: [...knob.othersDrawn],
        });
    }));
}

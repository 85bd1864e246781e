// widgets/playground.ts — Level 5, "The keys": the reader writes float map(vec3 p) with the library
// at hand, and the playground links it with the same linker as every figure, compiles it once typing
// stops, draws it with Level 4's renderer (its stage switches and cost view) and an orbit camera,
// checks its slope on the GPU, and shares, keeps and exports it. The reader's code is untrusted:
// every loop of it ends within a budget per pixel (lib/playground/loops.ts), and a program that
// stopped the GPU does not run again unasked (widgets/parts/playground-guard.ts).
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import type { Program } from '../lib/gl/program.ts';
import { composeShader } from '../lib/glsl/compose.ts';
import { stagesOf } from '../lib/scenes/renderer.ts';
import { orbitEye } from '../lib/scenes/fractals.ts';
import type { Vec2, Vec3 } from '../lib/vec.ts';
import { sdSphere } from '../lib/sdf.ts';
import { playgroundPixel } from '../lib/playground/render.ts';
import { PLAYGROUND, PLAYGROUND_SCHEMA } from '../lib/playground/schema.ts';
import { linkProgram, stagedProgram } from '../lib/playground/program.ts';
import { parseSliders } from '../lib/playground/sliders.ts';
import { PRESETS } from '../lib/playground/presets.ts';
import type { ProgramSpec, WidgetState, Target } from './base/gl-widget.ts';
import { addOrbitDrag, yawPitchOrbit } from './parts/orbit-drag.ts';
import { type Running, fragmentLog, linkIssue, linked, sliderIssues } from './parts/playground-compile.ts';
import { ProgramGuard } from './parts/playground-guard.ts';
import { ReaderSliders } from './parts/playground-sliders.ts';
import { type PlaygroundView, mountPlaygroundView } from './parts/playground-view.ts';
import { playgroundExports } from './parts/playground-exports.ts';
import { runFieldCheck } from './parts/playground-check.ts';
import { cutLoopLines } from './parts/playground-loops.ts';
import { LinkMaker, readPlaygroundLink } from './parts/playground-link.ts';
import { playgroundStore } from './parts/playground-store.ts';
import { FrameGovernor } from './parts/frame-governor.ts';
import { PlaygroundClock } from './parts/playground-clock.ts';

const FIRST_LOOK_SCALE = 0.12; // a linked program's first frame: small, so a slow one costs little
const STILL_PIXELS = 5_000; // without WebGL2 the twin paints about this many pixels, scaled up
const SLIDERS_AT_REST_MS = 400; // the budget's report follows a slider once it has rested this long

export default class Playground extends FullscreenWidget<typeof PLAYGROUND_SCHEMA> {
    readonly guard = new ProgramGuard();
    readonly view: PlaygroundView;
    readonly sliders: ReaderSliders;
    /** The program drawn now, and the one before it (to return to when this one fails its trial). */
    running: Running;
    private previous: Running;
    private wanted: string;
    private firstLook = false;
    private linkPending = false;
    private startKnobs: Record<string, number> = {};
    private gl: WebGL2RenderingContext | null = null;
    private checkDue = true;
    private loopsDue: ReturnType<typeof setTimeout> | undefined;
    protected override readonly governor = new FrameGovernor(() => this.invalidate());
    private readonly links = new LinkMaker(this);
    readonly clock: PlaygroundClock;
    /** The z of the grid slice the STL export samples now. */
    gridZ = 0;

    constructor(figure: HTMLElement) {
        const fallback = linked(PRESETS[0].source)!;
        super(figure, fallback.linked, PLAYGROUND_SCHEMA);
        const text = playgroundStore.text ?? PRESETS[0].source;
        this.running = linked(this.guard.lastGood ?? '') ?? fallback;
        this.previous = this.running;
        this.wanted = text;
        this.view = mountPlaygroundView(this, text, {
            changed: (source) => this.compile(source),
            load: (source) => this.compile(source),
            rerun: () => (this.guard.release(), this.compile(this.wanted)),
            share: (button) => this.links.share(button),
            stages: (stages) => this.set(stages),
            exports: playgroundExports(this, new URL('../stl-worker.js', import.meta.url)),
        });
        this.sliders = new ReaderSliders(this.view.slidersBox, () => (this.governor.moved(), this.stateChanged(), this.invalidate(), this.reportLoopsAtRest()));
        this.sliders.show(parseSliders(this.running.source).sliders);
        this.clock = new PlaygroundClock(this, (box) => this.bindSlider('time', box));
        this.view.cameraBox.before(this.clock.box);
        this.clock.follow(this.running.source);
        // A reader who asked the system for less motion gets a still picture; Play still works.
        if (matchMedia('(prefers-reduced-motion: reduce)').matches) this.state = { ...this.state, paused: true };
        this.bindSlider('distance', this.view.cameraBox);
        this.bindToggle('stepCost', this.view.cameraBox);
        addOrbitDrag(this.parts.canvas, yawPitchOrbit(() => this.state, (orbit) => this.set(orbit)));
        this.parts.canvas.setAttribute('aria-label', `${this.parts.canvas.getAttribute('aria-label')}: drag to turn the camera, or use the arrow keys; the wheel, a pinch, + and − move it nearer and farther`);
        this.parts.canvas.addEventListener('webglcontextlost', () => this.contextLost());
        if (this.guard.blocked !== null && this.guard.blocked === text) this.view.blocked('The last time this code ran, the page stopped before its first frame finished.');
        const payload = readPlaygroundLink(location.hash);
        if (payload !== null) {
            this.linkPending = true;
            void payload.then((decoded) => this.openLink(decoded));
        }
    }

    get eye(): Vec3 { return orbitEye(this.state); }
    /** Links and compiles the reader's source; only a program that compiles replaces the picture. */
    compile(source: string, knobs: Record<string, number> = {}): void {
        this.wanted = source;
        playgroundStore.text = source;
        this.stateChanged();
        const link = linkProgram(source);
        const notes = sliderIssues(parseSliders(source).issues);
        if (!link.ok) return this.view.editor.setIssues([linkIssue(link), ...notes]);
        const gl = this.gl && !this.gl.isContextLost() ? this.gl : null;
        if (!gl) return; // compiled once the context is there (setup)
        const program = stagedProgram(link.linked, this.renderView);
        const issues = fragmentLog(gl, composeShader(program.scene, program.defines));
        this.view.editor.setIssues([...(issues ?? []), ...notes]);
        // A link's first look is for a program it brings in; any other keeps the full size.
        const firstLook = this.firstLook;
        this.firstLook = false;
        if (issues !== null || this.guard.blocked === source) return;
        if (source === this.running.source) return this.takeKnobs(knobs);
        this.previous = this.running;
        this.running = { source, linked: link.linked, loops: link.loops };
        this.firstLook = firstLook;
        this.sliders.show(parseSliders(source).sliders, knobs);
        this.clock.follow(source);
        this.startKnobs = {};
        this.guard.start(source);
        this.checkAgain();
        this.view.clearNote();
        this.invalidate();
    }

    /** A link to the program that runs now still brings its sliders' values. */
    private takeKnobs(knobs: Record<string, number>): void {
        this.startKnobs = {};
        if (Object.keys(knobs).length === 0) return;
        this.sliders.show(parseSliders(this.running.source).sliders, knobs);
        this.stateChanged();
        this.invalidate();
    }

    /** After every change the reader makes: the link for it is made ahead of a click. */
    protected override stateChanged(): void {
        this.view.showRenderer(this.state, this.state.stepCost, PLAYGROUND.march.maxSteps);
        this.links.refreshAfterFrame();
    }

    protected override programSpec(): ProgramSpec { return stagedProgram(this.running.linked, this.renderView); }
    /** The renderer's stages on and whether the cost view is: what the program is pruned to. */
    get renderView() { return { stages: stagesOf(this.state), costView: this.state.stepCost }; }

    protected override setup(gl: WebGL2RenderingContext): void {
        this.gl = gl;
        if (!this.linkPending && this.guard.blocked !== this.wanted) queueMicrotask(() => this.compile(this.wanted, this.startKnobs));
    }

    /** Without WebGL2 no code of the reader's runs: the still is the twin's blank sphere (radius 1). */
    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return playgroundPixel((p) => sdSphere(p, 1), fragCoord, resolution, this.eye, [0, 0, 0], this.renderView.stages);
    }

    protected override stillPixels(): number { return STILL_PIXELS; }
    protected override resolutionScale(): number {
        if (this.firstLook) return FIRST_LOOK_SCALE;
        if (this.clock.playing) this.governor.moved();
        return super.resolutionScale();
    }

    /** While code that reads u_time plays, each frame is motion; paused, one still frame. */
    protected override animating(): boolean { return this.clock.playing; }

    protected override showReadouts(): void { this.clock.show(); }

    protected uniforms() {
        const e = PLAYGROUND.stlExtent;
        return { u_time: this.clock.frameTime(), u_eye: this.eye, u_target: [0, 0, 0], u_gridMin: [-e, -e, -e], u_gridMax: [e, e, e], u_gridZ: this.gridZ, ...this.sliders.uniforms };
    }

    protected override draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        const start = performance.now();
        super.draw(gl, program, target);
        const source = this.running.source;
        if (gl.getParameter(gl.FRAMEBUFFER_BINDING) !== null) return;
        if (!this.guard.waiting(source)) return this.checkLater();
        // Reading one pixel waits for the frame: its time is what the guard judges.
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        const ms = performance.now() - start;
        if (!this.guard.drew(source, ms)) return this.returnToPrevious(`This code took ${(ms / 1000).toFixed(1)} s to draw one frame, too long to keep.`);
        if (this.firstLook) {
            this.firstLook = false;
            this.guard.start(source); // the full-size frame is judged again
            return this.invalidate();
        }
        this.checkLater();
    }

    /** Every reader's change is motion: the governor may draw it smaller until the knobs rest. */
    override set(patch: Parameters<FullscreenWidget<typeof PLAYGROUND_SCHEMA>['set']>[0]): void {
        if ('time' in patch || 'paused' in patch) this.clock.restart();
        super.set(patch);
        this.governor.moved();
    }

    /** The field check and the budget's report, once per program after its first frame, read back from the GPU. */
    private checkLater(): void {
        if (!this.checkDue) return;
        this.checkDue = false;
        setTimeout(() => {
            if (!this.gl || this.gl.isContextLost()) return;
            this.reportLoops();
            this.view.showCheck(runFieldCheck(this, this.running.source));
        }, 0);
    }

    /** The checks are due for the program drawn from now on; until they run, they say nothing. */
    private checkAgain(): void {
        this.checkDue = true;
        this.view.showCheck(null);
        this.view.showCutLoops([]);
    }

    /** Names the loops the budget cut short in the picture as drawn now. */
    private reportLoops(): void {
        this.view.showCutLoops(this.running.loops.length > 0 ? cutLoopLines(this) : []);
    }

    /** A slider may make a loop run longer: the report follows it once it rests. */
    private reportLoopsAtRest(): void {
        if (this.running.loops.length === 0) return;
        clearTimeout(this.loopsDue);
        this.loopsDue = setTimeout(() => this.gl && !this.gl.isContextLost() && this.reportLoops(), SLIDERS_AT_REST_MS);
    }

    protected override setStatus(status: WidgetState): void {
        // A linked program is not the figure's until its link is read.
        super.setStatus(this.linkPending && status === 'ready' ? 'loading' : status);
    }

    private openLink(decoded: Awaited<ReturnType<typeof readPlaygroundLink>>): void {
        this.linkPending = false;
        if (decoded === null || decoded.link === null) {
            this.view.note(`This link could not be read (${decoded?.reason ?? 'no payload'}): the playground shows its own scene instead.`);
        } else {
            const { source, knobs, camera, switches, time } = decoded.link;
            this.set({ ...camera, ...switches, ...time });
            this.view.starts.openLink(source);
            this.startKnobs = knobs;
            this.firstLook = true;
            if (this.guard.blocked === source) this.view.blocked('This code stopped the GPU the last time it ran here.');
            this.wanted = source;
        }
        if (this.guard.blocked !== this.wanted) this.compile(this.wanted, this.startKnobs);
        this.invalidate();
    }

    private contextLost(): void {
        const blamed = this.guard.lost();
        if (blamed !== null) this.returnToPrevious('The GPU stopped while drawing this code (a loop that never ends, or a frame that takes seconds) and the browser reset it.');
        else this.view.note('The browser took the GPU away from this page for a moment; the picture comes back by itself.');
    }

    private returnToPrevious(what: string): void {
        this.running = this.previous.source === this.guard.blocked ? linked(PRESETS[0].source)! : this.previous;
        this.firstLook = false;
        this.checkAgain();
        this.sliders.show(parseSliders(this.running.source).sliders);
        this.clock.follow(this.running.source);
        this.view.blocked(`${what} The picture is back to the last code that drew in time; yours stays in the editor.`);
        this.invalidate();
    }
}

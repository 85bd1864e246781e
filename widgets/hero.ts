// widgets/hero.ts — the landing page's live picture: three shapes melting into one another, one
// distance function marched per pixel with a soft shadow, ambient occlusion and a reflection.
// It animates gently, holds still under prefers-reduced-motion, and pauses on request.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { HERO, heroStillColor } from '../lib/scenes/hero.ts';
import scene from '../shaders/scenes/hero.frag';
import type { Schema } from '../lib/state.ts';
import { marchDefines } from './parts/march-knobs.ts';
import { type Slider, addButton, addReadout, addSlider } from './parts/knobs.ts';
import { paintPixels } from './parts/fallback.ts';
import { element } from './parts/figure.ts';

const SCHEMA = {
    paused: { kind: 'boolean', default: false },
    time: { kind: 'number', min: 0, max: HERO.period, default: HERO.stillTime },
} satisfies Schema;

// Shadows and a second march per pixel are costly on a software rasterizer: draw a quarter of the
// pixels and let CSS scale them up; the soft, glowing scene loses little.
const RESOLUTION_SCALE = 0.5;
// Without WebGL2 the twin paints the still on the CPU: about this many pixels, scaled up.
const FALLBACK_PIXELS = 6_000;

export default class Hero extends GLWidget<typeof SCHEMA> {
    private readonly playButton: HTMLButtonElement;
    private readonly slider: Slider;
    private readonly note: HTMLOutputElement;
    private readonly reducedMotion = matchMedia('(prefers-reduced-motion: reduce)');
    /** performance.now() when the state last changed: playing shows state.time plus the seconds since. */
    private playedFrom = 0;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        // Pausing holds the moment on screen; playing goes on from the moment held.
        this.playButton = addButton(this.parts.knobs, '', () => this.set({ paused: !this.state.paused, time: this.moment() }));
        this.slider = addSlider(this.parts.knobs, {
            label: 'time',
            description: 'moment of the animation, in seconds',
            ...SCHEMA.time,
            step: 0.05,
            value: this.state.time,
            format: (s) => `${s.toFixed(1)} s`,
            onInput: (time) => this.set({ time }),
        });
        this.note = addReadout(this.parts.knobs, 'why the picture is still');
        // A reader who asked the system for less motion gets a still picture; Play still works.
        if (this.reducedMotion.matches) this.state = { ...this.state, paused: true };
        this.reducedMotion.addEventListener('change', (event) => {
            if (event.matches) this.set({ paused: true, time: HERO.stillTime });
            else this.showNote();
        });
        this.stateChanged();
    }

    protected override resolutionScale(): number {
        return RESOLUTION_SCALE;
    }

    /**
     * The moment on screen. The state holds still while the picture plays (state.time is where
     * playing started), so a permalink or a test reads one stable state.
     */
    moment(): number {
        if (this.state.paused) return this.state.time;
        return (this.state.time + (performance.now() - this.playedFrom) / 1000) % HERO.period;
    }

    protected override stateChanged(): void {
        this.playedFrom = performance.now();
        this.playButton.textContent = this.state.paused ? '▶ Play' : '❚❚ Pause';
        this.playButton.setAttribute('aria-label', this.state.paused ? 'play the animation' : 'pause the animation');
        this.slider.set(this.moment());
        this.showNote();
    }

    private showNote(): void {
        this.note.textContent = this.state.paused && this.reducedMotion.matches
            ? 'Held still because your system asks for reduced motion; Play animates it anyway.'
            : '';
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: marchDefines(HERO.march) };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        const moment = this.moment();
        this.slider.set(moment);
        setUniforms(gl, program, { u_resolution: [target.width, target.height], u_time: moment });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        // The base draws on demand: asking for the next frame is what keeps the animation going.
        if (!this.state.paused) this.invalidate();
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        const scale = Math.min(1, Math.sqrt(FALLBACK_PIXELS / (width * height)));
        const small = element('canvas');
        small.width = Math.max(1, Math.round(width * scale));
        small.height = Math.max(1, Math.round(height * scale));
        const smallContext = small.getContext('2d');
        if (!smallContext) return;
        paintPixels(smallContext, small.width, small.height, (fragCoord) => heroStillColor(fragCoord, [small.width, small.height], this.state.time));
        context.imageSmoothingQuality = 'high';
        context.drawImage(small, 0, 0, width, height);
    }
}

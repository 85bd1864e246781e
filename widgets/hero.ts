// widgets/hero.ts — the landing page's live picture: three shapes melting into one another, one
// distance function marched per pixel with a soft shadow, ambient occlusion and a reflection.
// It animates gently, holds still under prefers-reduced-motion, and pauses on request.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { HERO, HERO_SCHEMA, heroStillColor } from '../lib/scenes/hero.ts';
import { marchDefines } from '../lib/march-knobs.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/hero.frag';
import { type Slider, addButton, addReadout } from './parts/knobs.ts';
import { FrameGovernor } from './parts/frame-governor.ts';
import { showText } from './parts/figure.ts';

// Without WebGL2 the twin paints the still on the CPU: about this many pixels, scaled up.
const FALLBACK_PIXELS = 6_000;

export default class Hero extends FullscreenWidget<typeof HERO_SCHEMA> {
    private readonly playButton: HTMLButtonElement;
    private readonly slider: Slider;
    private readonly note: HTMLOutputElement;
    private readonly reducedMotion = matchMedia('(prefers-reduced-motion: reduce)');
    /** performance.now() when the state last changed: playing shows state.time plus the seconds since. */
    private playedFrom = 0;
    /** Shadows and a second march per pixel are costly on a software rasterizer: while it plays, fewer pixels, scaled up by CSS. */
    protected override readonly governor = new FrameGovernor(() => this.invalidate());

    constructor(figure: HTMLElement) {
        super(figure, scene, HERO_SCHEMA);
        // Pausing holds the moment on screen; playing goes on from the moment held.
        this.playButton = addButton(this.parts.knobs, '', () => this.set({ paused: !this.state.paused, time: this.moment() }));
        this.slider = this.bindSlider('time');
        // A moment picked on the slider stays on screen: moving it pauses.
        this.slider.input.addEventListener('input', () => this.set({ paused: true }));
        this.note = addReadout(this.parts.knobs, 'why the picture is still');
        // A reader who asked the system for less motion gets a still picture; Play still works.
        if (this.reducedMotion.matches) this.state = { ...this.state, paused: true };
        this.reducedMotion.addEventListener('change', (event) => {
            if (event.matches) this.set({ paused: true, time: HERO.stillTime });
            else this.showNote();
        });
    }

    /** While it plays, each frame is motion; paused, the governor's rest draws one frame at full resolution. */
    protected override resolutionScale(): number {
        if (!this.state.paused) this.governor.moved();
        return super.resolutionScale();
    }

    protected override animating(): boolean {
        return !this.state.paused;
    }

    /**
     * The moment on screen. The state holds still while the picture plays (state.time is where
     * playing started), so a permalink or a test reads one stable state.
     */
    moment(): number {
        if (this.state.paused) return this.state.time;
        return (this.state.time + (performance.now() - this.playedFrom) / 1000) % HERO.period;
    }

    /** What a permalink saves: the moment on screen, so the link opens on what the reader saw. */
    shownState() {
        return { ...this.state, time: this.moment() };
    }

    protected override stateChanged(): void {
        this.playedFrom = performance.now();
    }

    protected override showReadouts(): void {
        showText(this.playButton, this.state.paused ? '▶ Play' : '❚❚ Pause');
        this.playButton.setAttribute('aria-label', this.state.paused ? 'play the animation' : 'pause the animation');
        this.slider.set(this.moment());
        this.showNote();
    }

    private showNote(): void {
        showText(this.note, this.state.paused && this.reducedMotion.matches
            ? 'Held still because your system asks for reduced motion; Play animates it anyway.'
            : '');
    }

    protected override defines() {
        return marchDefines(HERO.march);
    }

    protected uniforms() {
        const moment = this.moment();
        this.slider.set(moment);
        return { u_time: moment };
    }

    protected override stillPixels(): number {
        return FALLBACK_PIXELS;
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return heroStillColor(fragCoord, resolution, this.state.time);
    }
}

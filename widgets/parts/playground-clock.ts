// The playground's clock for code that reads u_time: a play/pause button and a time slider, shown
// only while the running code names u_time. Playing, the moment on screen runs on from state.time
// and loops every PLAYGROUND.period seconds; the state holds still while it plays, so a permalink
// or a test reads one stable state.
import { PLAYGROUND } from '../../lib/playground/schema.ts';
import { codeTokens } from '../../lib/playground/tokens.ts';
import { type Slider, addButton } from './knobs.ts';
import { element, showText } from './figure.ts';

type Timed = {
    state: { time: number; paused: boolean };
    set(patch: { time?: number; paused?: boolean }): void;
};

/** Whether the reader's code reads u_time outside its comments and preprocessor lines. */
export function readsTime(source: string): boolean {
    return codeTokens(source).some((token) => token.text === 'u_time');
}

export class PlaygroundClock {
    readonly box = element('div', 'playground-clock');
    readonly button: HTMLButtonElement;
    private readonly slider: Slider;
    private used = false;
    /** performance.now() when state.time was last on screen while playing. */
    private from = performance.now();

    constructor(private readonly widget: Timed, bindSlider: (box: HTMLElement) => Slider) {
        this.button = addButton(this.box, '', () => widget.set({ paused: !widget.state.paused, time: this.moment() }));
        this.slider = bindSlider(this.box);
        // A moment picked on the slider stays on screen: moving it pauses.
        this.slider.input.addEventListener('input', () => widget.set({ paused: true }));
        this.box.hidden = true;
    }

    /** Follows the running code: the controls show only while it reads u_time. */
    follow(source: string): void {
        this.used = readsTime(source);
        this.box.hidden = !this.used;
    }

    /** Whether frames are drawn one after another: code that reads u_time, playing. */
    get playing(): boolean { return this.used && !this.widget.state.paused; }

    /** The state's time or paused changed: playing goes on from the state's time. */
    restart(): void { this.from = performance.now(); }

    /** The moment on screen, in seconds. */
    moment(): number {
        const time = this.widget.state.time;
        if (!this.playing) return time;
        return (time + (performance.now() - this.from) / 1000) % PLAYGROUND.period;
    }

    /** The moment a frame draws, which the slider follows. */
    frameTime(): number {
        const moment = this.moment();
        this.slider.set(moment);
        return moment;
    }

    show(): void {
        const paused = this.widget.state.paused;
        showText(this.button, paused ? '▶ Play' : '❚❚ Pause');
        this.button.setAttribute('aria-label', paused ? 'play the animation' : 'pause the animation');
    }
}

// The playground's Copy link: the source, the reader's slider values, the camera, the renderer's
// switches and the clock, compressed into the hash (#playground?code=…), or a plain word when the link would be
// too long; and the link read back when the page opens with one. Compression is asynchronous, so the link is made
// ahead after every change, once the frame that shows the change is drawn, and a click finds it ready and writes
// the address at once.
import { type Decoded, type Encoded, type PlaygroundLink, decodeLink, encodeLink } from '../../lib/playground/permalink.ts';
import { linkPayload } from './playground-store.ts';
import { STAGES } from '../../lib/render/stages.ts';
import { afterNextFrame } from './after-frame.ts';

type Shares = {
    state: { yaw: number; pitch: number; distance: number; stepCost: boolean; paused: boolean } & Record<(typeof STAGES)[number], boolean>;
    view: { editor: { value: string }; note(text: string): void };
    sliders: { uniforms: Record<string, number> };
    clock: { moment(): number };
};

/** The decoded link of this hash, or null when the hash holds no playground link. */
export function readPlaygroundLink(hash: string): Promise<Decoded> | null {
    const payload = linkPayload(hash);
    return payload === null ? null : decodeLink(payload);
}

export class LinkMaker {
    private made: { key: string; encoded: Promise<Encoded> } | null = null;
    private due = false;

    constructor(private readonly widget: Shares) {}

    /** Makes the link for what the reader sees now, unless it is made already. */
    refresh(): Promise<Encoded> {
        const { state } = this.widget;
        const switches = Object.fromEntries([...STAGES, 'stepCost' as const].map((name) => [name, state[name]]));
        const link: PlaygroundLink = { source: this.widget.view.editor.value, knobs: this.widget.sliders.uniforms, camera: { yaw: state.yaw, pitch: state.pitch, distance: state.distance }, switches, time: { time: this.widget.clock.moment(), paused: state.paused } };
        const key = JSON.stringify(link);
        if (this.made?.key !== key) this.made = { key, encoded: encodeLink(link) };
        return this.made.encoded;
    }

    /** Makes the link in a task after the next frame: a change's frame does not wait for its link (1.4 ms). */
    refreshAfterFrame(): void {
        if (this.due) return;
        this.due = true;
        afterNextFrame(() => {
            this.due = false;
            void this.refresh();
        });
    }

    async share(button: HTMLButtonElement): Promise<void> {
        const encoded = await this.refresh();
        if (!encoded.ok) {
            this.widget.view.note(`No link made: ${encoded.reason}.`);
            button.textContent = 'Too long for a link';
        } else {
            const url = new URL(location.href);
            url.hash = `playground?code=${encoded.payload}`;
            history.replaceState(null, '', url.href);
            button.textContent = await navigator.clipboard.writeText(url.href).then(() => 'Link copied', () => 'Link is in the address bar');
        }
        setTimeout(() => (button.textContent = 'Copy link'), 1500);
    }
}

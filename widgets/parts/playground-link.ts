// The playground's Copy link: the source, the reader's slider values and the camera, compressed
// into the hash (#playground?code=…), or a plain word when the link would be too long; and the
// link read back when the page opens with one.
import { type Decoded, decodeLink, encodeLink } from '../../lib/playground/permalink.ts';
import { linkPayload } from './playground-store.ts';

type Shares = {
    state: { yaw: number; pitch: number; distance: number };
    view: { editor: { value: string }; note(text: string): void };
    sliders: { uniforms: Record<string, number> };
};

/** The decoded link of this hash, or null when the hash holds no playground link. */
export function readPlaygroundLink(hash: string): Promise<Decoded> | null {
    const payload = linkPayload(hash);
    return payload === null ? null : decodeLink(payload);
}

export async function sharePlaygroundLink(widget: Shares, button: HTMLButtonElement): Promise<void> {
    const { yaw, pitch, distance } = widget.state;
    const encoded = await encodeLink({ source: widget.view.editor.value, knobs: widget.sliders.uniforms, camera: { yaw, pitch, distance } });
    if (!encoded.ok) {
        widget.view.note(`No link made: ${encoded.reason}.`);
        button.textContent = 'Too long for a link';
    } else {
        const url = new URL(location.href);
        url.hash = `playground?code=${encoded.payload}`;
        history.replaceState(null, '', url.href);
        button.textContent = await navigator.clipboard.writeText(url.href).then(() => 'Link copied', () => 'Link is in the address bar');
    }
    setTimeout(() => (button.textContent = 'Copy link'), 1500);
}

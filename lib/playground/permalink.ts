// The playground's permalink: its source, knobs, camera, the renderer's switches and the clock as JSON, deflated (deflate-raw) and
// written in base64url for the address's hash. Decoding never throws: anything malformed,
// truncated, oversized or of the wrong shape gives null and the reason.

export type PlaygroundLink = {
    source: string;
    /** Knob values by name (march knobs and the reader's sliders); the widget clamps each. */
    knobs: Record<string, number>;
    /** The orbit camera's numbers by name (yaw, pitch, distance, …); the widget clamps each. */
    camera: Record<string, number>;
    /** The renderer's switches by name (its stages, the cost view); a link without them keeps the defaults. */
    switches: Record<string, boolean>;
    /** The clock of u_time: the moment shown and whether it plays; a link without it keeps the defaults. */
    time?: { time: number; paused: boolean };
};

/** A link longer than this many characters of payload is reported rather than made. */
export const LINK_LIMIT = 8192;
/** The most a payload may inflate to: a source is far smaller, and a deflate bomb stops here. */
export const INFLATED_LIMIT = 64 * 1024;
const MAX_NUMBERS = 64;
const VERSION = 1;

export type Encoded = { ok: true; payload: string } | { ok: false; reason: string };
export type Decoded = { link: PlaygroundLink; reason: null } | { link: null; reason: string };

export async function encodeLink(link: PlaygroundLink): Promise<Encoded> {
    const json = new TextEncoder().encode(JSON.stringify({ v: VERSION, ...link }));
    const deflated = await new Response(new Blob([json]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer();
    const payload = toBase64Url(new Uint8Array(deflated));
    if (payload.length > LINK_LIMIT) {
        return { ok: false, reason: `this program makes a link of ${(payload.length / 1024).toFixed(1)} KB, over the ${LINK_LIMIT / 1024} KB a link can carry: copy the code instead` };
    }
    return { ok: true, payload };
}

export async function decodeLink(payload: string): Promise<Decoded> {
    if (typeof payload !== 'string' || payload.length === 0) return fail('the link is empty');
    if (payload.length > 2 * LINK_LIMIT) return fail('the link is longer than any the playground makes');
    if (!/^[A-Za-z0-9_-]+$/.test(payload) || payload.length % 4 === 1) return fail('the link is not base64url');
    const inflated = await inflate(fromBase64Url(payload));
    if (typeof inflated === 'string') return fail(inflated);
    let json: unknown;
    try {
        json = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(inflated));
    } catch {
        return fail('the link does not hold text in JSON');
    }
    return checkShape(json);
}

function fail(reason: string): Decoded {
    return { link: null, reason };
}

/** The inflated bytes, or the reason they cannot be had. */
async function inflate(bytes: Uint8Array<ArrayBuffer>): Promise<Uint8Array | string> {
    const reader = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
    const chunks: Uint8Array[] = [];
    let total = 0;
    try {
        for (;;) {
            const { done, value } = await reader.read();
            if (done) break;
            total += value.length;
            if (total > INFLATED_LIMIT) {
                reader.cancel().catch(() => {});
                return `the link inflates past ${INFLATED_LIMIT / 1024} KB`;
            }
            chunks.push(value);
        }
    } catch {
        return 'the link is not deflated data, or is cut short';
    }
    const out = new Uint8Array(total);
    let offset = 0;
    for (const chunk of chunks) {
        out.set(chunk, offset);
        offset += chunk.length;
    }
    return out;
}

function checkShape(json: unknown): Decoded {
    if (!isRecord(json) || json.v !== VERSION) return fail('the link is not a playground link of this version');
    if (typeof json.source !== 'string') return fail('the link has no source text');
    // Tabs and newlines are code; other control characters never are.
    if (/[\u0000-\u0008\u000B\u000C\u000E-\u001F\u007F]/.test(json.source)) return fail('the source holds control characters');
    const knobs = numbers(json.knobs);
    const camera = numbers(json.camera);
    const switches = json.switches === undefined ? {} : flags(json.switches);
    if (!knobs) return fail('the knobs are not a record of names and finite numbers');
    if (!camera) return fail('the camera is not a record of names and finite numbers');
    if (!switches) return fail('the switches are not a record of names and true or false');
    if (json.time === undefined) return { link: { source: json.source, knobs, camera, switches }, reason: null };
    const time = isRecord(json.time) ? json.time : {};
    if (!(typeof time.time === 'number' && Number.isFinite(time.time) && typeof time.paused === 'boolean')) return fail('the time is not a moment and whether it plays');
    return { link: { source: json.source, knobs, camera, switches, time: { time: time.time, paused: time.paused } }, reason: null };
}

function isRecord(x: unknown): x is Record<string, unknown> {
    return typeof x === 'object' && x !== null && !Array.isArray(x);
}

/** A flat record of identifier names to values that pass `valid`, or null; names are GLSL identifiers, so never markup. */
function record<T>(x: unknown, valid: (value: unknown) => value is T): Record<string, T> | null {
    if (!isRecord(x)) return null;
    const entries = Object.entries(x);
    if (entries.length > MAX_NUMBERS) return null;
    const out: Record<string, T> = {};
    for (const [name, value] of entries) {
        if (!/^(?!__)[A-Za-z_]\w{0,63}$/.test(name) || !valid(value)) return null;
        out[name] = value;
    }
    return out;
}

const numbers = (x: unknown) => record(x, (value): value is number => typeof value === 'number' && Number.isFinite(value));
const flags = (x: unknown) => record(x, (value): value is boolean => typeof value === 'boolean');

function toBase64Url(bytes: Uint8Array): string {
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array<ArrayBuffer> {
    const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
    return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

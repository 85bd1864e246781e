// The playground's permalink in Node (which has CompressionStream): a round trip, the size limit,
// and hostile payloads that must give null with a reason, never an exception.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { INFLATED_LIMIT, LINK_LIMIT, type PlaygroundLink, decodeLink, encodeLink } from '../../lib/playground/permalink.ts';
import { PRESETS } from '../../lib/playground/presets.ts';
import { seededRandom } from '../helpers/random.ts';

const link: PlaygroundLink = { source: PRESETS[1].source, knobs: { maxSteps: 96, blend: 0.25 }, camera: { yaw: -0.4, pitch: 0.3, distance: 4.5 }, switches: { reflection: false, stepCost: true }, time: { time: 7.5, paused: true } };

async function deflated(bytes: Uint8Array<ArrayBuffer>): Promise<string> {
    const out = new Uint8Array(await new Response(new Blob([bytes]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer());
    return Buffer.from(out).toString('base64url');
}
const deflatedJson = (value: unknown) => deflated(new TextEncoder().encode(JSON.stringify(value)));

describe('permalink codec', () => {
    test('a program round-trips, and its link is base64url and far below the limit', async () => {
        const encoded = await encodeLink(link);
        assert.ok(encoded.ok);
        assert.match(encoded.payload, /^[A-Za-z0-9_-]+$/);
        assert.ok(encoded.payload.length < link.source.length, `${encoded.payload.length} characters`);
        assert.deepEqual(await decodeLink(encoded.payload), { link, reason: null });
    });

    test('a link made before it carried switches and the time opens with none, so the renderer keeps its defaults', async () => {
        const { switches: _, time: __, ...older } = link;
        assert.deepEqual(await decodeLink(await deflatedJson({ v: 1, ...older })), { link: { ...older, switches: {} }, reason: null });
    });

    test('a program too big for a link is reported, not made', async () => {
        const random = seededRandom(7);
        // Random digits barely compress: about 2.4 characters of payload per 5 of source.
        const source = `// ${Array.from({ length: 20_000 }, () => Math.floor(random() * 10)).join('')}\nfloat map(vec3 p) { return length(p) - 1.0; }`;
        const encoded = await encodeLink({ ...link, source });
        assert.equal(encoded.ok, false);
        assert.match(encoded.ok ? '' : encoded.reason, new RegExp(`over the ${LINK_LIMIT / 1024} KB`));
    });

    const hostile: [string, () => Promise<string> | string, RegExp][] = [
        ['empty', () => '', /empty/],
        ['not base64url', () => 'abc$%def', /base64url/],
        ['markup', () => '<img src=x onerror=alert(1)>', /base64url/],
        ['an impossible base64 length', () => 'abcde', /base64url/],
        ['garbage base64', () => 'SGVsbG8gd29ybGQgdGhpcyBpcyBub3QgZGVmbGF0ZQ', /not deflated|JSON/],
        ['truncated deflate', async () => (await encodeLink(link) as { payload: string }).payload.slice(0, 40), /cut short|JSON/],
        ['a deflate bomb', () => deflated(new Uint8Array(INFLATED_LIMIT * 16).fill(32)), /inflates past 64 KB/],
        ['invalid UTF-8', () => deflated(new Uint8Array([0x7b, 0xff, 0xfe, 0x7d])), /JSON/],
        ['JSON that is not an object', () => deflatedJson([1, 2, 3]), /version/],
        ['another version', () => deflatedJson({ ...link, v: 2 }), /version/],
        ['a source that is not text', () => deflatedJson({ ...link, v: 1, source: 42 }), /source/],
        ['control characters in the source', () => deflatedJson({ ...link, v: 1, source: 'float map(vec3 p) {\u0000}' }), /control/],
        ['a knob that is not a number', () => deflatedJson({ ...link, v: 1, knobs: { blend: '0.3' } }), /knobs/],
        ['a knob named with markup', () => deflatedJson({ ...link, v: 1, knobs: { '<script>': 1 } }), /knobs/],
        ['a knob named __proto__', () => deflatedJson({ ...link, v: 1, knobs: JSON.parse('{"__proto__": 1}') }), /knobs/],
        ['a huge number', () => deflated(new TextEncoder().encode(`{"v":1,"source":"","knobs":{"a":1e999},"camera":{}}`)), /knobs/],
        ['a camera that is an array', () => deflatedJson({ ...link, v: 1, camera: [1, 2] }), /camera/],
        ['a switch that is not true or false', () => deflatedJson({ ...link, v: 1, switches: { toneMap: 1 } }), /switches/],
        ['a time that is not a number', () => deflatedJson({ ...link, v: 1, time: { time: '3', paused: false } }), /time/],
        ['a time without whether it plays', () => deflatedJson({ ...link, v: 1, time: { time: 3 } }), /time/],
        ['far too long', () => 'A'.repeat(3 * LINK_LIMIT), /longer/],
    ];
    for (const [name, make, reason] of hostile) {
        test(`${name} gives null and a reason`, async () => {
            const decoded = await decodeLink(await make());
            assert.equal(decoded.link, null);
            assert.match(decoded.reason ?? '', reason);
        });
    }

    test('random payloads never throw', async () => {
        const random = seededRandom(99);
        const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
        for (let i = 0; i < 200; i++) {
            const payload = Array.from({ length: 1 + Math.floor(random() * 200) }, () => alphabet[Math.floor(random() * 64)]).join('');
            const decoded = await decodeLink(payload);
            assert.equal(decoded.link, null, payload);
        }
    });
});

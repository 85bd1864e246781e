// The frames browser tests share: a describe around a browser and the served site, one per software
// back end around a page opened with every widget ready, and golden-image cases run inside it.
import { type TestContext, after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { BACKENDS, type Backend, type BrowserSite, type WidgetPage, closeSite, openSite, openWidgetPage } from './browser.ts';
import { type Rgba, TOLERANCE, checkGolden } from './images.ts';
import { renderWidget, setWidgetState } from './widgets.ts';

export type BackendSession = WidgetPage & { backend: Backend };

/**
 * Runs `body` once per back end inside `describe("<subject> on <backend>")`, with `path` opened
 * before its tests and closed after them. The session's fields are set once `before` has run.
 */
export function forEachBackend(subject: string, path: string, body: (session: BackendSession) => void): void {
    for (const backend of Object.keys(BACKENDS) as Backend[]) {
        describe(`${subject} on ${backend}`, () => {
            const session = { backend } as BackendSession;
            before(async () => Object.assign(session, await openWidgetPage(backend, path)));
            after(() => closeSite(session));
            body(session);
        });
    }
}

/**
 * A test of the figure's behaviour, which no rasterizer changes: events, focus, the DOM, state,
 * permalinks, program caching, what the CPU computes for a readout or an overlay. It runs on
 * llvmpipe alone; whatever judges the GPU's pixels or counts is a plain `test`, run on both.
 */
export function behaviourTest(session: BackendSession, name: string, body: (t: TestContext) => Promise<void> | void): void {
    if (session.backend === 'llvmpipe') test(name, body);
}

/** Checks an image against golden `name` at the back end's tolerance; only llvmpipe may rewrite it. */
export function assertGolden(name: string, image: Rgba, backend: Backend): void {
    const result = checkGolden(name, image, TOLERANCE[backend], { canUpdate: backend === 'llvmpipe' });
    assert.ok(result.ok, result.message);
}

/** A golden case: its name, the state it sets and the size it renders at (320 × 160 unless given). */
export type GoldenCase = readonly [name: string, state: Readonly<Record<string, unknown>>, size?: readonly [number, number]];

/** One test per case: `widget` after the case's state, rendered offscreen, against golden `<widget>-<name>`. */
export function goldenTests(session: BackendSession, widget: string, cases: readonly GoldenCase[], prepare?: () => Promise<void>): void {
    for (const [name, state, [width, height] = [320, 160]] of cases) {
        test(`matches its golden image: ${name}`, async () => {
            await prepare?.();
            await setWidgetState(session.page, widget, state);
            assertGolden(`${widget}-${name}`, await renderWidget(session.page, widget, width, height), session.backend);
        });
    }
}

/** `describe(title)` around a browser on `backend` and the served site, open for its tests. */
export function describeWithSite(title: string, backend: Backend | 'no-webgl', body: (session: BrowserSite) => void): void {
    describe(title, () => {
        const session = {} as BrowserSite;
        before(async () => Object.assign(session, await openSite(backend)));
        after(() => closeSite(session));
        body(session);
    });
}

// Every widget's schema against the hostile permalinks a reader can paste: each field set to NaN,
// to ±1e999 or to markup, and markup or a flood of keys it does not know, all give its defaults.
// (tests/browser/input.test.ts proves on every page that a widget reads such a link this way.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from '../helpers/root.ts';
import { type Schema, decodeState, defaultState } from '../../lib/state.ts';
import { WORKBENCH_SCHEMA } from '../../lib/scenes/boolean-workbench.ts';
import { PROBE_SCHEMA } from '../../lib/scenes/distance-probe.ts';
import { DOMAIN_SCHEMA } from '../../lib/scenes/domain-tricks.ts';
import { SLICER_SCHEMA } from '../../lib/scenes/field-slicer.ts';
import { FIELD_VIEWS_SCHEMA } from '../../lib/scenes/field-views.ts';
import { FIRST_LIGHT_SCHEMA } from '../../lib/scenes/first-light.ts';
import { FRACTALS_SCHEMA } from '../../lib/scenes/fractals.ts';
import { ART_SCHEMA } from '../../lib/scenes/generative-art.ts';
import { GRADIENT_NEEDLES_SCHEMA } from '../../lib/scenes/gradient-needles.ts';
import { HERO_SCHEMA } from '../../lib/scenes/hero.ts';
import { PROMISE_SCHEMA } from '../../lib/scenes/lipschitz-promise.ts';
import { LIVE_GLYPH_SCHEMA } from '../../lib/scenes/live-glyph.ts';
import { LOOK_AT_SCHEMA } from '../../lib/scenes/look-at-camera.ts';
import { PLAYGROUND_SCHEMA } from '../../lib/playground/schema.ts';
import { REFLECTIONS_SCHEMA } from '../../lib/scenes/reflections.ts';
import { RENDERER_SCHEMA } from '../../lib/scenes/renderer.ts';
import { SMOOTH_SCHEMA } from '../../lib/scenes/smooth-union.ts';
import { STEPPER_SCHEMA } from '../../lib/scenes/sphere-stepper.ts';

const SCHEMAS: Record<string, Schema> = {
    'boolean-workbench': WORKBENCH_SCHEMA, 'distance-probe': PROBE_SCHEMA, 'domain-tricks': DOMAIN_SCHEMA, 'field-slicer': SLICER_SCHEMA,
    'field-views': FIELD_VIEWS_SCHEMA, 'first-light': FIRST_LIGHT_SCHEMA, fractals: FRACTALS_SCHEMA, 'generative-art': ART_SCHEMA,
    'gradient-needles': GRADIENT_NEEDLES_SCHEMA, hero: HERO_SCHEMA, 'lipschitz-promise': PROMISE_SCHEMA, 'live-glyph': LIVE_GLYPH_SCHEMA,
    'look-at-camera': LOOK_AT_SCHEMA, playground: PLAYGROUND_SCHEMA, reflections: REFLECTIONS_SCHEMA, renderer: RENDERER_SCHEMA,
    'smooth-union': SMOOTH_SCHEMA, 'sphere-stepper': STEPPER_SCHEMA,
};

const MARKUP = '<img src=x onerror=alert(1)>';

test('every widget of the site has its schema checked here', () => {
    const widgets = readdirSync(join(ROOT, 'widgets')).filter((file) => file.endsWith('.ts')).map((file) => file.replace(/\.ts$/, ''));
    assert.deepEqual(widgets.sort(), Object.keys(SCHEMAS).sort());
});

for (const [name, schema] of Object.entries(SCHEMAS)) {
    test(`${name}: NaN, ±1e999 or markup in any field, markup and a flood of unknown keys all give the defaults`, () => {
        const defaults = defaultState(schema);
        for (const value of ['NaN', '1e999', '-1e999', MARKUP]) {
            const query = new URLSearchParams(Object.keys(schema).map((key) => [key, value])).toString();
            assert.deepEqual({ ...defaults, ...decodeState(schema, query) }, defaults, `${name}: every field = ${value}`);
        }
        for (const query of ['%%%', `x=${MARKUP}&${'a=1&'.repeat(500)}`]) assert.deepEqual(decodeState(schema, query), {}, `${name}: ${query.slice(0, 40)}`);
    });
}

// A widget's state is a flat record described by a schema: every number has its safe range, so
// knobs, permalinks and tests all go through one clamp, and malformed input falls back to defaults.
// A field also carries what its control shows (label, description, step, scale, format), so a
// knob is written once, beside the scene it belongs to.

/** What a field's control shows: the label before its value (a symbol such as `ε`) and what a screen reader hears. */
export type ControlFacts = { label?: string; description?: string };

export type NumberField = ControlFacts & {
    kind: 'number'; min: number; max: number; default: number; integer?: boolean;
    /** The slider's step in value units; on a log scale, the step of log10(value). */
    step?: number;
    scale?: 'linear' | 'log';
    format?: (value: number) => string;
};
export type BooleanField = ControlFacts & { kind: 'boolean'; default: boolean };
export type ChoiceField<T extends string = string> = ControlFacts & {
    kind: 'choice'; options: readonly T[]; default: T;
    /** What each option reads as, where it is more than its value. */
    optionLabels?: Readonly<Record<T, string>>;
};
export type Field = NumberField | BooleanField | ChoiceField;
export type Schema = Record<string, Field>;

export type StateOf<S extends Schema> = {
    [K in keyof S]: S[K] extends NumberField ? number : S[K] extends BooleanField ? boolean : S[K] extends ChoiceField<infer T> ? T : never;
};

export function defaultState<S extends Schema>(schema: S): StateOf<S> {
    return Object.fromEntries(Object.entries(schema).map(([key, field]) => [key, field.default])) as StateOf<S>;
}

/** x within [min, max]; anything not finite gives min. */
export function clamp(x: number, min: number, max: number): number {
    return Number.isFinite(x) ? Math.min(max, Math.max(min, x)) : min;
}

/** One value made safe for its field: clamped, rounded, or the default when it cannot be read. */
export function sanitizeValue(field: Field, value: unknown): number | boolean | string {
    switch (field.kind) {
        case 'number': {
            const x = typeof value === 'number' ? value : typeof value === 'string' && value.trim() !== '' ? Number(value) : Number.NaN;
            if (!Number.isFinite(x)) return field.default;
            const clamped = Math.min(field.max, Math.max(field.min, x));
            return field.integer ? Math.round(clamped) : clamped;
        }
        case 'boolean':
            if (typeof value === 'boolean') return value;
            return value === '1' || value === 'true' ? true : value === '0' || value === 'false' ? false : field.default;
        case 'choice':
            return typeof value === 'string' && field.options.includes(value) ? value : field.default;
    }
}

/** Keeps the known keys of a patch, each made safe; unknown keys are dropped. */
export function sanitizePatch<S extends Schema>(schema: S, patch: Record<string, unknown>): Partial<StateOf<S>> {
    const safe: Record<string, unknown> = {};
    for (const [key, value] of Object.entries(patch)) {
        if (Object.hasOwn(schema, key)) safe[key] = sanitizeValue(schema[key], value);
    }
    return safe as Partial<StateOf<S>>;
}

/** `sliceZ=0.3&view=cost`: the state's non-default fields, for a permalink. */
export function encodeState<S extends Schema>(schema: S, state: StateOf<S>): string {
    const params = new URLSearchParams();
    for (const [key, field] of Object.entries(schema)) {
        const value = (state as Record<string, unknown>)[key];
        if (value === field.default) continue;
        params.set(key, typeof value === 'number' ? formatLinkNumber(value, field as NumberField) : typeof value === 'boolean' ? (value ? '1' : '0') : String(value));
    }
    return params.toString();
}

/** The shortest digits that read back as exactly this number; a hair from zero, against the field's range, is zero. */
function formatLinkNumber(value: number, field: NumberField): string {
    return Math.abs(value) < 1e-12 * (field.max - field.min) ? '0' : String(value);
}

/** Reads what encodeState wrote; anything malformed falls back to that field's default. */
export function decodeState<S extends Schema>(schema: S, text: string): Partial<StateOf<S>> {
    let params: URLSearchParams;
    try {
        params = new URLSearchParams(text);
    } catch {
        return {};
    }
    return sanitizePatch(schema, Object.fromEntries([...params].filter(([key]) => Object.hasOwn(schema, key))));
}

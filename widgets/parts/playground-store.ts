// What the playground keeps across a reload, in localStorage: the editor's text, the code the reader
// last typed and the code of the last link they opened (both kept in the "Start from" list), the
// last program that drew in time, and the program on trial (adopted, not yet drawn in time). A trial
// still recorded when the page opens is a program that stopped the page: it never runs again unasked.
// Storage may be missing or full (a private window): then nothing is kept and nothing fails.

const KEYS = {
    text: 'signed-distance/playground/text',
    yours: 'signed-distance/playground/yours',
    linked: 'signed-distance/playground/linked',
    good: 'signed-distance/playground/good',
    trial: 'signed-distance/playground/trial',
} as const;
type Key = keyof typeof KEYS;

function read(key: Key): string | null {
    try {
        return localStorage.getItem(KEYS[key]);
    } catch {
        return null;
    }
}

function write(key: Key, value: string | null): void {
    try {
        if (value === null) localStorage.removeItem(KEYS[key]);
        else localStorage.setItem(KEYS[key], value);
    } catch {
        // Not kept: the playground works the same for this visit.
    }
}

export const playgroundStore = {
    get text() { return read('text'); },
    set text(value: string | null) { write('text', value); },
    get good() { return read('good'); },
    set good(value: string | null) { write('good', value); },
    get trial() { return read('trial'); },
    set trial(value: string | null) { write('trial', value); },
    get yours() { return read('yours'); },
    set yours(value: string | null) { write('yours', value); },
    get linked() { return read('linked'); },
    set linked(value: string | null) { write('linked', value); },
};

/** The payload of a playground link in this address's hash (`#playground?code=…`), or null. */
export function linkPayload(hash: string): string | null {
    const match = /^#playground\?(?:[^#]*&)?code=([^&#]*)/.exec(hash);
    return match ? match[1] : null;
}

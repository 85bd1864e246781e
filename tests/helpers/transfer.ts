// Typed arrays made in a page, carried to Node as base64: a JSON array of numbers, what
// page.evaluate otherwise sends, costs about twenty times more (a 480 × 240 RGBA8 picture: 1 s
// against 50 ms on llvmpipe's page).
import type { JSHandle, Page } from 'playwright-core';

type View = Uint8Array | Uint8ClampedArray | Float32Array;
type Picture<V extends View> = { width: number; height: number; data: V };
type Made<T> = T | Promise<T>;

/** What `make(arg)` returns in the page, a typed array or a picture of one, its bytes as base64. */
async function carry<A>(page: Page, make: (arg: A) => Made<View | Picture<View>>, arg: A): Promise<{ width: number; height: number; bytes: Uint8Array }> {
    const handle = (await page.evaluateHandle(make as never, arg as never)) as JSHandle<View | Picture<View>>;
    try {
        const { width, height, base64 } = await handle.evaluate((made) => {
            const view = ArrayBuffer.isView(made) ? made : made.data;
            const bytes = new Uint8Array(view.buffer, view.byteOffset, view.byteLength);
            let text = '';
            for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
            return { width: ArrayBuffer.isView(made) ? 0 : made.width, height: ArrayBuffer.isView(made) ? 0 : made.height, base64: btoa(text) };
        });
        // A fresh copy, so that a float view of it starts at an aligned offset.
        return { width, height, bytes: new Uint8Array(Buffer.from(base64, 'base64')) };
    } finally {
        await handle.dispose();
    }
}

/** A byte array that `make(arg)` returns in the page. */
export async function pageBytes<A>(page: Page, make: (arg: A) => Made<Uint8Array | Uint8ClampedArray>, arg: A): Promise<Uint8Array> {
    return (await carry(page, make, arg)).bytes;
}

/** A picture of bytes that `make(arg)` returns in the page (an ImageData, a widget's readback). */
export async function pagePicture<A>(page: Page, make: (arg: A) => Made<Picture<Uint8Array | Uint8ClampedArray>>, arg: A): Promise<Picture<Uint8Array>> {
    const { width, height, bytes } = await carry(page, make, arg);
    return { width, height, data: bytes };
}

/** A Float32Array that `make(arg)` returns in the page, as plain numbers (each float32 exactly). */
export async function pageFloats<A>(page: Page, make: (arg: A) => Made<Float32Array>, arg: A): Promise<number[]> {
    const { bytes } = await carry(page, make, arg);
    return Array.from(new Float32Array(bytes.buffer, 0, bytes.byteLength / 4));
}

// Draws once into an offscreen texture of an exact size and reads it back: what tests compare with
// the twin and the goldens, bytes or (with EXT_color_buffer_float) raw floats. A test that needs
// one pixel of a large picture draws only that pixel (a scissor), the rest left at zero.

export type PixelReadback = { width: number; height: number; data: Uint8Array | Float32Array };

export function renderOffscreen(gl: WebGL2RenderingContext, width: number, height: number, float: boolean, draw: () => void, onlyPixel?: readonly [number, number]): PixelReadback {
    if (float && !gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, float ? gl.RGBA32F : gl.RGBA8, width, height);
    const framebuffer = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    try {
        if (onlyPixel) {
            gl.enable(gl.SCISSOR_TEST);
            gl.scissor(onlyPixel[0], onlyPixel[1], 1, 1);
        }
        draw();
        gl.disable(gl.SCISSOR_TEST);
        const data = float ? new Float32Array(width * height * 4) : new Uint8Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, float ? gl.FLOAT : gl.UNSIGNED_BYTE, data);
        return { width, height, data };
    } finally {
        gl.disable(gl.SCISSOR_TEST);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.deleteFramebuffer(framebuffer);
        gl.deleteTexture(texture);
    }
}

// Puts a glyph texture (lib/glyph/glyph-texture.ts) on the GPU as integer bytes (RG8UI) in the bound
// TEXTURE_2D: read by texelFetch only, so one level and nearest filtering make it complete.
import type { GlyphTexture } from '../glyph/glyph-texture.ts';

export function uploadGlyphTexture(gl: WebGL2RenderingContext, texture: GlyphTexture): void {
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RG8UI, texture.size, texture.size, 0, gl.RG_INTEGER, gl.UNSIGNED_BYTE, texture.data);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
}

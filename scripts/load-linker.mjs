// Loads lib/glsl/link.ts in Node (which does not run TypeScript) by bundling it with esbuild.
import { build } from 'esbuild';
import { join } from 'node:path';

let linker;

export async function loadLinker(root) {
    if (!linker) {
        const result = await build({ entryPoints: [join(root, 'lib/glsl/link.ts')], bundle: true, format: 'esm', platform: 'node', write: false });
        const code = result.outputFiles[0].text;
        linker = await import(`data:text/javascript;base64,${Buffer.from(code).toString('base64')}`);
    }
    return linker;
}

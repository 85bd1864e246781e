// esbuild plugin: importing a shader entry (.frag, .vert) runs the GLSL linker at build time and
// yields the linked shader as data, so a broken include fails the build with its file and line.
import { readFileSync, existsSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { loadLinker } from './load-linker.mjs';

export function shaderPlugin(root) {
    const shadersDir = join(root, 'shaders');
    return {
        name: 'glsl-linker',
        async setup(build) {
            const { linkShader } = await loadLinker(root);
            build.onLoad({ filter: /\.(frag|vert)$/ }, (args) => {
                const entry = relative(shadersDir, args.path).split('\\').join('/');
                const watchFiles = [];
                const read = (path) => {
                    const file = join(shadersDir, path);
                    if (!existsSync(file)) return undefined;
                    watchFiles.push(file);
                    return readFileSync(file, 'utf8');
                };
                try {
                    const linked = linkShader(entry, read);
                    return { contents: `export default ${JSON.stringify(linked)};`, loader: 'js', watchFiles, resolveDir: dirname(args.path) };
                } catch (error) {
                    return { errors: [{ text: error.message }] };
                }
            });
        },
    };
}

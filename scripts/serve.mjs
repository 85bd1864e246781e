// npm start's last step: serves dist/ on http://localhost:${PORT:-8080}/ and prints the URL.
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './static-server.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const { url } = await serve(join(root, 'dist'), Number(process.env.PORT ?? 8080));
console.log(`Signed Distance is served at ${url}  (Ctrl+C stops it)`);

// Maps a driver's compile log from source-string numbers to shaders/<file>:<line>.
// ANGLE, Mesa and glslang all write "ERROR: <string>:<line>: message".

export function mapCompileLog(log: string, files: string[]): string {
    return log
        .split('\n')
        .map((line) => line.trim())
        .filter((line) => line !== '')
        .map((line) =>
            line.replace(/^(ERROR|WARNING): (\d+):(\d+): /, (_, kind: string, string: string, lineNumber: string) => {
                const file = files[Number(string) - 1] ?? 'defines';
                return `${file}:${lineNumber}: ${kind.toLowerCase()}: `;
            }),
        )
        .join('\n');
}

// Types of both package entries (node.mjs and web.mjs): the API of grasp_bandit.d.ts, ready on import.
export * from "./grasp_bandit.js";
import * as api from "./grasp_bandit.js";

/**
 * Resolves to the module's API. The package is ready when its import resolves (in Node, in browsers and in
 * bundlers alike); `init()` exists so that code written as `await init()` works the same everywhere.
 */
export default function init(): Promise<typeof api>;

// The study worker without a bundler: workers see no import map, so the package is imported by its path.
import { serveStudies } from "./study-worker.js";

serveStudies(import("./node_modules/grasp-bandit/web.mjs"));

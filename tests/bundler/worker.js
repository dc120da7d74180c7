// A module worker that runs the study off the main thread (bundled: the package by its name).
import { serveStudies } from "./study-worker.js";

serveStudies(import("grasp-bandit"));

// The body of the study worker: runs `runStudy` on each message and posts progress and the report back.
// `loading` is the package's import() promise. The handler is set at once and awaits it: a worker that
// imported the package statically would set its handler only after the package's top-level await, and a
// message posted meanwhile would find no handler (Chromium drops it).
export function serveStudies(loading) {
  self.onmessage = async ({ data: config }) => {
    try {
      const { runStudy } = await loading;
      const report = runStudy(config, (done, total) => {
        if (done === total || done % 10 === 0) self.postMessage({ progress: [done, total] });
      });
      self.postMessage({ report });
    } catch (e) {
      self.postMessage({ error: e.message });
    }
  };
}

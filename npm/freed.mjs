// After `free()`, wasm-bindgen's glue passes a null pointer to Rust on any further call, which Rust can only
// report as "null pointer passed to rust". This module remembers which objects were freed and answers for
// them in JS terms instead: "this BanditSession was freed". It patches the classes of the glue in place
// (every exported class with a `free` method), so both package entries and everything they export see it.
import * as glue from "./grasp_bandit.js";

const freed = new WeakSet();

/** The error for a use of `object` after `free()`. */
function freedError(className, member) {
  return new Error(`this ${className} was freed: ${member} cannot be used after free() (create a new ${className})`);
}

for (const [className, value] of Object.entries(glue)) {
  if (typeof value !== "function" || typeof value.prototype?.free !== "function") continue;
  const proto = value.prototype;
  for (const name of Object.getOwnPropertyNames(proto)) {
    if (name === "constructor" || name === "free" || name.startsWith("__")) continue;
    const d = Object.getOwnPropertyDescriptor(proto, name);
    if (typeof d.value === "function") {
      const method = d.value;
      d.value = {
        [name](...args) {
          if (freed.has(this)) throw freedError(className, `${name}()`);
          return method.apply(this, args);
        },
      }[name];
    }
    if (d.get) {
      const get = d.get;
      d.get = function () {
        if (freed.has(this)) throw freedError(className, name);
        return get.call(this);
      };
    }
    Object.defineProperty(proto, name, d);
  }
  const free = proto.free;
  // Freeing twice is harmless, as in the glue.
  proto.free = function free_() {
    if (freed.has(this)) return;
    freed.add(this);
    free.call(this);
  };
  if (Symbol.dispose) proto[Symbol.dispose] = proto.free;
}

// After `free()`, wasm-bindgen's glue passes a null pointer to Rust on any further call, which Rust can only
// report as "null pointer passed to rust"; a method called on something else than an instance of its class
// (`const f = session.nextArm; f()`) throws a TypeError from inside the glue. This module checks both before
// the glue runs and answers in JS terms instead: "this BanditSession was freed", "nextArm() must be called on
// a BanditSession". It patches the classes of the glue in place (every exported class with a `free` method),
// so both package entries and everything they export see it.
import * as glue from "./grasp_bandit.js";

const freed = new WeakSet();

/** The error for a use of `object` after `free()`, or on a `this` that is no instance of the class. */
function misuse(object, Class, className, member) {
  if (freed.has(object)) {
    return new Error(`this ${className} was freed: ${member} cannot be used after free() (create a new ${className})`);
  }
  if (!(object instanceof Class)) {
    const got = object === null ? "null" : typeof object === "object" ? "another object" : typeof object === "undefined" ? "undefined" : `a ${typeof object}`;
    return new Error(`${member} must be used on a ${className}, got ${got}`);
  }
  return null;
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
          const error = misuse(this, value, className, `${name}()`);
          if (error) throw error;
          return method.apply(this, args);
        },
      }[name];
    }
    if (d.get) {
      const get = d.get;
      d.get = function () {
        const error = misuse(this, value, className, name);
        if (error) throw error;
        return get.call(this);
      };
    }
    Object.defineProperty(proto, name, d);
  }
  const free = proto.free;
  // Freeing twice is harmless, as in the glue.
  proto.free = function free_() {
    if (freed.has(this)) return;
    const error = misuse(this, value, className, "free()");
    if (error) throw error;
    freed.add(this);
    free.call(this);
  };
  if (Symbol.dispose) proto[Symbol.dispose] = proto.free;
}

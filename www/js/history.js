// Undo and redo: snapshots of the scene as JSON text, so nothing can alias them.

export class History {
  constructor(limit = 500) {
    this.limit = limit;
    this.past = [];
    this.future = [];
  }

  /** Record `scene` as the state before an edit. */
  record(scene) {
    this.past.push(JSON.stringify(scene));
    if (this.past.length > this.limit) this.past.shift();
    this.future = [];
  }

  /** The scene before `current`, or null; `current` becomes redoable. */
  undo(current) {
    if (!this.past.length) return null;
    this.future.push(JSON.stringify(current));
    return JSON.parse(this.past.pop());
  }

  /** The scene undone last, or null. */
  redo(current) {
    if (!this.future.length) return null;
    this.past.push(JSON.stringify(current));
    return JSON.parse(this.future.pop());
  }
}

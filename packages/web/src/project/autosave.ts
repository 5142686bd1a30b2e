/** The autosave: the last project text in IndexedDB (one record), so a reload or a crash loses no work. */

const dbName = 'hone';
const storeName = 'autosave';
const key = 'current';

/** What is kept: the project text and the picture's name. */
export interface SavedWork {
  readonly text: string;
  readonly name: string;
  /** The picture's kind in the editor (a restored sample stays the sample). */
  readonly kind?: 'sample' | 'file';
  readonly savedAt: number;
}

function open(factory: IDBFactory): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const req = factory.open(dbName, 1);
    req.onupgradeneeded = () => req.result.createObjectStore(storeName);
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error);
  });
}

async function run<T>(factory: IDBFactory, mode: IDBTransactionMode, fn: (store: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  const db = await open(factory);
  try {
    return await new Promise<T>((resolve, reject) => {
      const tx = db.transaction(storeName, mode);
      const req = fn(tx.objectStore(storeName));
      tx.oncomplete = () => resolve(req.result);
      tx.onerror = tx.onabort = () => reject(tx.error ?? req.error);
    });
  } finally {
    db.close();
  }
}

/** Writes the work (replacing the last autosave). */
export function saveWork(work: SavedWork, factory: IDBFactory = indexedDB): Promise<unknown> {
  return run(factory, 'readwrite', (s) => s.put(work, key));
}

/** The last autosave, or null. */
export async function loadWork(factory: IDBFactory = indexedDB): Promise<SavedWork | null> {
  const v = (await run(factory, 'readonly', (s) => s.get(key))) as SavedWork | undefined;
  return v && typeof v.text === 'string' ? v : null;
}

/** Forgets the autosave. */
export function clearWork(factory: IDBFactory = indexedDB): Promise<unknown> {
  return run(factory, 'readwrite', (s) => s.delete(key));
}

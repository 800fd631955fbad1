// RL Lab's service worker: the app works offline once it has been opened.
//
// - On install it caches every file of the build (the page, every view's
//   module, the stylesheet, the layouts and the catalogue files): the list
//   and the version are written into this file after each build by
//   scripts/offline.sh, so a hall with bad Wi-Fi needs only one earlier visit.
// - Files whose names carry their content hash (trunk's `name-<hash>.js`,
//   `.wasm`, `.css`) never change: they come from the cache. Every other
//   file — the page, the views' modules (their names are fixed), the
//   catalogue files, the layouts — comes from the network when there is one
//   and from the cache when there is none, so the cache never hands an old
//   module to a new page, and a new deployment is seen at once.
// - A new version's install replaces the old cache when it activates.
// - Every URL is relative to this file: the app works from any sub-folder.
const VERSION = 'rl-lab-dev';
const FILES = [];

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(VERSION)
      .then((cache) => cache.addAll(FILES.map((f) => new URL(f, self.location).href)))
      .then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith('rl-lab-') && k !== VERSION).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

/** A file named by its content hash (it never changes). */
const HASHED = /-[0-9a-f]{16}(_bg)?\.[a-z]+$/;

self.addEventListener('fetch', (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== 'GET' || url.origin !== self.location.origin) return;
  if (HASHED.test(url.pathname)) {
    event.respondWith(caches.match(request).then((cached) => cached || fetch(request)));
    return;
  }
  // The page is cached under its folder's URL ("./"), whatever the query.
  const key = request.mode === 'navigate' ? new URL('./', self.location).href : request;
  event.respondWith(
    fetch(request)
      .then((response) => {
        if (response.ok) {
          const copy = response.clone();
          caches.open(VERSION).then((cache) => cache.put(key, copy));
        }
        return response;
      })
      .catch(() => caches.match(key).then((cached) => cached || Response.error())),
  );
});

// RL Lab's service worker: the app works offline once it has been opened.
//
// - On install it caches every file of the build (the page, every view's
//   module, the stylesheet, the layouts and the catalogue files): the list
//   and the version are written into this file after each build by
//   scripts/offline.sh, so a hall with bad Wi-Fi needs only one earlier visit.
// - The page itself (a navigation) comes from the network when there is one,
//   so a new deployment is seen at once, and from the cache when there is
//   none. Every other file is named by its content hash (trunk's file names),
//   so the cache never hands an old module to a new page: a new page names
//   new files, which the new version's install has cached.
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

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  if (request.mode === 'navigate') {
    // The page: the network's when it answers, else the cached one.
    event.respondWith(
      fetch(request)
        .then((response) => {
          if (response.ok) {
            const copy = response.clone();
            caches.open(VERSION).then((cache) => cache.put(new URL('./', self.location).href, copy));
          }
          return response;
        })
        .catch(() => caches.match(new URL('./', self.location).href, { ignoreSearch: true })
          .then((cached) => cached || caches.match(new URL('index.html', self.location).href))),
    );
    return;
  }
  // Everything else: the cache's copy (content-hashed names), else the network.
  event.respondWith(
    caches.match(request, { ignoreSearch: false }).then((cached) => cached || fetch(request)),
  );
});

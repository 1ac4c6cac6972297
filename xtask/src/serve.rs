//! The demo's static file server, on [`tiny_http`] (HTTP parsing, keep-alive, chunking and
//! `HEAD` are the crate's; what is left here is the mapping of a URL to a file).
//!
//! GET and HEAD of files under one directory, a thread per request. `/` and directories serve
//! their `index.html`; a directory without the trailing slash is redirected to it. Paths are
//! percent-decoded (`percent-encoding`) and any `..` segment, backslash or NUL is refused, so
//! nothing outside the directory can be named (symbolic links inside it are followed, as the
//! assembler's choice). Unknown files are 404, other methods 405.
//!
//! Tests (and other tools) bind port 0 with [`Server::bind`], read [`Server::url`], and
//! drive it with [`Server::serve_one`] or run it in the background with [`Server::spawn`].

use std::io::{self, Write};
use std::net::{Ipv4Addr, SocketAddr};
use std::path::{Path, PathBuf};
use std::thread::JoinHandle;

use tiny_http::{Header, Method, Request, Response, StatusCode};

use crate::Result;

/// The `Content-Type` for a file, from its extension (case-insensitive): the types the demo
/// and the consumer apps serve, text with its charset.
pub fn mime_type(path: &Path) -> &'static str {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    match ext.as_str() {
        "html" | "htm" => "text/html; charset=utf-8",
        "js" | "mjs" | "cjs" => "text/javascript; charset=utf-8",
        "wasm" => "application/wasm",
        "css" => "text/css; charset=utf-8",
        "svg" => "image/svg+xml",
        "json" | "map" => "application/json",
        "png" => "image/png",
        "ico" => "image/x-icon",
        "jpg" | "jpeg" => "image/jpeg",
        "gif" => "image/gif",
        "webp" => "image/webp",
        "txt" | "md" => "text/plain; charset=utf-8",
        "ts" => "text/plain; charset=utf-8",
        "woff2" => "font/woff2",
        _ => "application/octet-stream",
    }
}

/// The relative file path a request target names, or `None` if it is malformed or tries to
/// leave the served directory. The query and fragment are ignored.
pub fn url_to_relative(target: &str) -> Option<PathBuf> {
    let path = target.split(['?', '#']).next()?;
    if !path.starts_with('/') {
        return None;
    }
    let decoded = percent_encoding::percent_decode_str(path)
        .decode_utf8()
        .ok()?;
    // A `%` not followed by two hex digits is kept literally by the decoder: refuse it.
    if decoded.contains(['\\', '\0', '%']) {
        return None;
    }
    let mut rel = PathBuf::new();
    for segment in decoded.split('/') {
        match segment {
            "" | "." => {}
            ".." => return None,
            s if s.contains(':') => return None,
            s => rel.push(s),
        }
    }
    Some(rel)
}

/// A bound, not yet serving, static file server.
pub struct Server {
    http: tiny_http::Server,
    root: PathBuf,
}

impl Server {
    /// Binds `127.0.0.1:port` (0 = any free port) to serve `root`.
    pub fn bind(root: &Path, port: u16) -> io::Result<Server> {
        let http =
            tiny_http::Server::http((Ipv4Addr::LOCALHOST, port)).map_err(io::Error::other)?;
        Ok(Server {
            http,
            root: root.to_path_buf(),
        })
    }

    /// The bound address (with the real port when bound to port 0).
    pub fn addr(&self) -> SocketAddr {
        self.http
            .server_addr()
            .to_ip()
            .unwrap_or_else(|| SocketAddr::from((Ipv4Addr::LOCALHOST, 0)))
    }

    /// `http://127.0.0.1:PORT/`.
    pub fn url(&self) -> String {
        format!("http://{}/", self.addr())
    }

    /// Answers one request, on this thread.
    pub fn serve_one(&self) -> io::Result<()> {
        let request = self.http.recv()?;
        respond(request, &self.root)
    }

    /// Serves until the process ends, a thread per request.
    pub fn serve_forever(self) -> io::Result<()> {
        for request in self.http.incoming_requests() {
            let root = self.root.clone();
            std::thread::spawn(move || {
                if let Err(e) = respond(request, &root) {
                    if !matches!(
                        e.kind(),
                        io::ErrorKind::BrokenPipe | io::ErrorKind::ConnectionReset
                    ) {
                        eprintln!("serve: {e}");
                    }
                }
            });
        }
        Ok(())
    }

    /// Serves in a background thread; returns the URL and the thread.
    pub fn spawn(self) -> (String, JoinHandle<io::Result<()>>) {
        let url = self.url();
        (url, std::thread::spawn(move || self.serve_forever()))
    }
}

/// Serves `dir` on `127.0.0.1:port` until the process is stopped, printing the URL first.
pub fn serve_dir(dir: &Path, port: u16) -> Result {
    if !dir.is_dir() {
        return Err(format!("{} is not a directory", dir.display()).into());
    }
    let server = Server::bind(dir, port)
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e} (try --port N)"))?;
    println!("Serving {} at {}", dir.display(), server.url());
    println!("(Ctrl-C to stop)");
    io::stdout().flush()?;
    server.serve_forever()?;
    Ok(())
}

fn header(name: &str, value: &str) -> Header {
    Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("ASCII header")
}

fn text(status: u16, message: String) -> Response<io::Cursor<Vec<u8>>> {
    Response::from_string(message + "\n")
        .with_status_code(StatusCode(status))
        .with_header(header("Content-Type", "text/plain; charset=utf-8"))
}

/// Answers `request` from the files under `root`.
fn respond(request: Request, root: &Path) -> io::Result<()> {
    let common = [
        header("Cache-Control", "no-cache"),
        header("X-Content-Type-Options", "nosniff"),
    ];
    let target = request.url().to_string();
    if !matches!(request.method(), Method::Get | Method::Head) {
        let r = text(405, format!("{} not allowed", request.method()))
            .with_header(header("Allow", "GET, HEAD"));
        return request.respond(common.into_iter().fold(r, Response::with_header));
    }
    let Some(rel) = url_to_relative(&target) else {
        let r = text(400, format!("bad path {target:?}"));
        return request.respond(common.into_iter().fold(r, Response::with_header));
    };
    let mut path = root.join(&rel);
    if path.is_dir() {
        let raw_path = target.split(['?', '#']).next().unwrap_or("/");
        if !raw_path.ends_with('/') {
            let r = text(301, "see the trailing slash".into())
                .with_header(header("Location", &format!("{raw_path}/")));
            return request.respond(common.into_iter().fold(r, Response::with_header));
        }
        path.push("index.html");
    }
    let file = std::fs::File::open(&path).and_then(|f| {
        if f.metadata()?.is_file() {
            Ok(f)
        } else {
            Err(io::ErrorKind::NotFound.into())
        }
    });
    match file {
        Ok(f) => {
            let r = Response::from_file(f).with_header(header("Content-Type", mime_type(&path)));
            request.respond(common.into_iter().fold(r, Response::with_header))
        }
        Err(_) => {
            let r = text(404, format!("not found: {target}"));
            request.respond(common.into_iter().fold(r, Response::with_header))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;
    use std::net::TcpStream;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// A fresh directory `…/site` with a secret file next to it (outside the served root).
    fn site() -> PathBuf {
        static N: AtomicUsize = AtomicUsize::new(0);
        let base = std::env::temp_dir().join(format!(
            "xtask-serve-{}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        let root = base.join("site");
        std::fs::create_dir_all(root.join("sub")).unwrap();
        std::fs::write(base.join("secret.txt"), "SECRET").unwrap();
        std::fs::write(root.join("index.html"), "<h1>hi</h1>").unwrap();
        std::fs::write(root.join("sub/index.html"), "sub").unwrap();
        std::fs::write(root.join("mod.wasm"), b"\0asm\x01\0\0\0").unwrap();
        std::fs::write(root.join("a b.js"), "export {}").unwrap();
        root
    }

    struct Reply {
        status: u16,
        head: String,
        body: Vec<u8>,
    }

    impl Reply {
        fn header(&self, name: &str) -> Option<&str> {
            self.head.lines().find_map(|l| {
                let (k, v) = l.split_once(':')?;
                k.eq_ignore_ascii_case(name).then(|| v.trim())
            })
        }
    }

    fn request(url: &str, raw: &str) -> Reply {
        let addr = url.trim_start_matches("http://").trim_end_matches('/');
        let mut s = TcpStream::connect(addr).unwrap();
        s.write_all(raw.as_bytes()).unwrap();
        let mut buf = Vec::new();
        s.read_to_end(&mut buf).unwrap();
        let split = buf.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
        let head = String::from_utf8(buf[..split].to_vec()).unwrap();
        let status = head.split(' ').nth(1).unwrap().parse().unwrap();
        Reply {
            status,
            head,
            body: buf[split + 4..].to_vec(),
        }
    }

    fn get(url: &str, path: &str) -> Reply {
        request(
            url,
            &format!("GET {path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"),
        )
    }

    fn spawn() -> String {
        Server::bind(&site(), 0).unwrap().spawn().0
    }

    #[test]
    fn serves_files_with_their_type() {
        let url = spawn();
        let r = get(&url, "/");
        assert_eq!(r.status, 200);
        assert_eq!(r.body, b"<h1>hi</h1>");
        assert_eq!(r.header("content-type"), Some("text/html; charset=utf-8"));
        assert_eq!(r.header("content-length"), Some("11"));
        let r = get(&url, "/mod.wasm?v=1");
        assert_eq!(r.status, 200);
        assert_eq!(r.header("content-type"), Some("application/wasm"));
        assert_eq!(r.body, b"\0asm\x01\0\0\0");
        let r = get(&url, "/a%20b.js");
        assert_eq!(r.status, 200);
        assert_eq!(
            r.header("content-type"),
            Some("text/javascript; charset=utf-8")
        );
        assert_eq!(get(&url, "/sub/").body, b"sub");
    }

    #[test]
    fn missing_files_are_404() {
        let url = spawn();
        assert_eq!(get(&url, "/nope.js").status, 404);
        assert_eq!(get(&url, "/sub/nope/").status, 404);
        assert_eq!(get(&url, "/favicon.ico").status, 404);
    }

    #[test]
    fn no_path_traversal() {
        let url = spawn();
        for path in [
            "/../secret.txt",
            "/%2e%2e/secret.txt",
            "/sub/..%2f..%2fsecret.txt",
            "/sub/%2E%2E/%2E%2E/secret.txt",
            "/..\\secret.txt",
            "/%5c..%5csecret.txt",
            "/%00",
            "/%zz",
            "secret.txt",
            "//etc/passwd",
        ] {
            let r = get(&url, path);
            assert!(
                r.status == 400 || r.status == 404,
                "{path}: status {}",
                r.status
            );
            assert!(
                !String::from_utf8_lossy(&r.body).contains("SECRET"),
                "{path}"
            );
        }
    }

    #[test]
    fn directory_redirects_head_and_methods() {
        let url = spawn();
        let r = get(&url, "/sub");
        assert_eq!(r.status, 301);
        assert_eq!(r.header("location"), Some("/sub/"));
        let r = request(
            &url,
            "HEAD /index.html HTTP/1.1\r\nConnection: close\r\n\r\n",
        );
        assert_eq!(r.status, 200);
        assert_eq!(r.header("content-length"), Some("11"));
        assert!(r.body.is_empty());
        let r = request(
            &url,
            "POST / HTTP/1.1\r\nContent-Length: 0\r\nConnection: close\r\n\r\n",
        );
        assert_eq!(r.status, 405);
        assert_eq!(request(&url, "garbage\r\n\r\n").status, 400);
    }

    #[test]
    fn serve_one_answers_one_request() {
        let server = Server::bind(&site(), 0).unwrap();
        assert_ne!(server.addr().port(), 0);
        let url = server.url();
        assert!(url.starts_with("http://127.0.0.1:"));
        let client = std::thread::spawn(move || get(&url, "/index.html").status);
        server.serve_one().unwrap();
        assert_eq!(client.join().unwrap(), 200);
    }

    #[test]
    fn mime_types() {
        for (file, want) in [
            ("index.html", "text/html; charset=utf-8"),
            ("a.js", "text/javascript; charset=utf-8"),
            ("a.mjs", "text/javascript; charset=utf-8"),
            ("pkg/ballcurve_bg.wasm", "application/wasm"),
            ("A.WASM", "application/wasm"),
            ("style.css", "text/css; charset=utf-8"),
            ("fig1.svg", "image/svg+xml"),
            ("package.json", "application/json"),
            ("shot.png", "image/png"),
            ("favicon.ico", "image/x-icon"),
            ("README", "application/octet-stream"),
        ] {
            assert_eq!(mime_type(Path::new(file)), want, "{file}");
        }
    }

    #[test]
    fn url_mapping() {
        assert_eq!(url_to_relative("/"), Some(PathBuf::new()));
        assert_eq!(
            url_to_relative("/pkg/a.js?x#y"),
            Some(PathBuf::from("pkg/a.js"))
        );
        assert_eq!(url_to_relative("/./a//b"), Some(PathBuf::from("a/b")));
        assert_eq!(url_to_relative("/a/../b"), None);
        assert_eq!(url_to_relative("/C:/x"), None);
        assert_eq!(url_to_relative("http://h/x"), None);
    }
}

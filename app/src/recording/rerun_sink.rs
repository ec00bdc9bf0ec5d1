use std::io::IsTerminal as _;
use std::net::{TcpStream, ToSocketAddrs as _};
use std::sync::Arc;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use anyhow::Context as _;
use quakesway_sim::runner::{Event, Frame, FrameSink, Summary};
use quakesway_sim::scenario::ResolvedScenario;
use rerun::{RecordingStream, RecordingStreamBuilder};

use super::frame_block::FrameBlock;
use super::grpc_guard::GrpcGuard;
use super::grpc_link::GrpcLink;
use super::recording_worker::RecordingWorker;
use super::rrd_writer::RrdWriter;
use super::static_scene::StaticScene;
use super::step_triage::StepTriage;
use super::worker_message::WorkerMessage;
use super::{RecordingOptions, RecordingTarget, ViewerUnavailable, viewer_install_hint};

/// A [`FrameSink`] that records a run for the Rerun viewer (see
/// [`super::EntityPaths`] for what it holds).
///
/// Frames are copied into blocks and handed over a bounded channel to a
/// worker thread (`quakesway-rerun`), so the simulation thread does almost
/// nothing per frame. Call [`Self::finish`] after the run; dropping the sink
/// instead abandons the recording (a file target then leaves no file).
pub struct RerunSink {
    target: RecordingTarget,
    options: RecordingOptions,
    tx: Option<SyncSender<WorkerMessage>>,
    recycled: Receiver<FrameBlock>,
    worker: Option<JoinHandle<anyhow::Result<u64>>>,
    rrd: Option<RrdWriter>,
    grpc: Option<Arc<GrpcLink>>,
    block: FrameBlock,
    triage: StepTriage,
    blocks_made: usize,
    block_started: Instant,
    frames_sent: u64,
    /// For [`RecordingTarget::Spawn`]: the viewer already running that the
    /// SDK streamed into instead of starting one.
    joined_viewer: Option<String>,
}

impl RerunSink {
    /// Frames per block at most.
    const BLOCK_FRAMES: usize = 4096;
    /// Operator-frames per block at most (about 10 MB), so that big crowds
    /// send often and hold little.
    const BLOCK_OPERATOR_FRAMES: usize = 1 << 15;
    /// How long a live viewer waits for a block at most.
    const LIVE_LATENCY: Duration = Duration::from_millis(50);
    /// How long frames wait for the worker at most otherwise: the worker
    /// keeps up during the run, and little is left for it when the run ends.
    const FILE_LATENCY: Duration = Duration::from_millis(100);
    /// Blocks in use at most: the one being filled, and those queued for or
    /// being logged by the worker. They circulate, so that their memory is
    /// allocated and touched once; when all are out, the run waits for the
    /// worker to hand one back.
    const POOL_BLOCKS: usize = 4;
    /// How long to wait for a TCP answer from a viewer.
    const PROBE_TIMEOUT: Duration = Duration::from_secs(2);
    /// How long a spawned viewer may take to listen.
    const SPAWN_TIMEOUT: Duration = Duration::from_secs(10);

    /// Starts a recording to `target`.
    ///
    /// Fails with [`ViewerUnavailable`] when a live viewer cannot be spawned
    /// or reached (the message says what to do); a caller reports that and
    /// runs without the viewer. Other errors (a file that cannot be created,
    /// standard output that is a terminal) are errors of the request.
    pub fn new(target: RecordingTarget, options: RecordingOptions) -> anyhow::Result<Self> {
        let mut joined_viewer = None;
        let (rrd, grpc) = match &target {
            RecordingTarget::File(path) => {
                if path.is_dir() {
                    anyhow::bail!("cannot record to a directory: {}", path.display());
                }
                (Some(RrdWriter::file(path, options.compress)?), None)
            }
            RecordingTarget::Stdout => {
                if std::io::stdout().is_terminal() {
                    anyhow::bail!(
                        "refusing to write a binary recording to the terminal: redirect it (`--rrd - > run.rrd`) \
                         or pipe it into the viewer (`--rrd - | rerun -`)"
                    );
                }
                (Some(RrdWriter::stdout(options.compress)?), None)
            }
            RecordingTarget::Spawn => {
                // The SDK's spawn starts no viewer when one already listens
                // on its default port: it streams into that one.
                let url = RecordingTarget::connect_url(None);
                joined_viewer = Self::probe(&url).is_ok().then_some(url);
                (None, Some(Self::spawn_viewer()?))
            }
            RecordingTarget::Connect(url) => (None, Some(Self::connect_viewer(url.as_deref())?)),
        };
        let (sink, grpc): (Box<dyn rerun::sink::LogSink>, _) = match (&rrd, grpc) {
            (Some(w), _) => (Box::new(w.clone()), None),
            (None, Some((guard, link))) => (Box::new(guard), Some(link)),
            (None, None) => anyhow::bail!("no way to record to {target}"),
        };
        let rec = Self::stream(&options, sink).with_context(|| format!("cannot start the recording to {target}"))?;
        let (tx, rx) = sync_channel(Self::POOL_BLOCKS);
        let (recycle, recycled) = sync_channel(Self::POOL_BLOCKS);
        let worker_options = options.clone();
        let worker = std::thread::Builder::new()
            .name("quakesway-rerun".to_owned())
            .spawn(move || RecordingWorker::new(rec, worker_options).run(rx, recycle))
            .context("cannot start the recording thread")?;
        let triage = StepTriage::new(options.pre_roll_secs);
        Ok(Self {
            target,
            options,
            tx: Some(tx),
            recycled,
            worker: Some(worker),
            rrd,
            grpc,
            block: FrameBlock::default(),
            triage,
            blocks_made: 0,
            block_started: Instant::now(),
            frames_sent: 0,
            joined_viewer,
        })
    }

    fn stream(options: &RecordingOptions, sink: Box<dyn rerun::sink::LogSink>) -> anyhow::Result<RecordingStream> {
        let application_id = rerun::ApplicationId::try_new(options.application_id.clone())
            .map_err(|err| anyhow::anyhow!("invalid application id {:?}: {err}", options.application_id))?;
        let mut builder = RecordingStreamBuilder::new(application_id).enabled(true);
        if let Some(id) = &options.recording_id {
            builder = builder.recording_id(id.clone());
        }
        let (_enabled, store_info, properties, batcher_config, hooks, _blueprint) = builder.into_args();
        Ok(RecordingStream::new(
            store_info,
            properties,
            batcher_config,
            hooks,
            sink,
        )?)
    }

    fn spawn_viewer() -> anyhow::Result<(GrpcGuard, Arc<GrpcLink>)> {
        // Not `wait_for_bind`: the SDK asserts on a viewer that does not bind
        // in debug builds; this waits for it here instead.
        let opts = rerun::SpawnOptions {
            hide_welcome_screen: true,
            ..Default::default()
        };
        // `spawn` itself warns on standard error when the viewer on PATH is
        // of another minor version than this SDK.
        let info = rerun::spawn(&opts).map_err(|err| {
            let why = match &err {
                rerun::SpawnError::ExecutableNotFoundInPath { .. } => "`rerun` is not on PATH".to_owned(),
                other => other.to_string(),
            };
            ViewerUnavailable(format!(
                "cannot spawn the Rerun viewer: {why}; {}",
                viewer_install_hint()
            ))
        })?;
        let url = format!("rerun+http://127.0.0.1:{}/proxy", info.port);
        let started = Instant::now();
        loop {
            match Self::probe(&url) {
                Ok(()) => break,
                Err(_) if started.elapsed() < Self::SPAWN_TIMEOUT => std::thread::sleep(Duration::from_millis(100)),
                Err(err) => {
                    return Err(ViewerUnavailable(format!(
                        "the Rerun viewer was started but does not answer at {url} within {} s ({err}); it needs a \
                         display: on a machine without one, save the recording with --rrd FILE and open it \
                         elsewhere; {}",
                        Self::SPAWN_TIMEOUT.as_secs(),
                        viewer_install_hint()
                    ))
                    .into());
                }
            }
        }
        GrpcGuard::connect(&url)
    }

    fn connect_viewer(url: Option<&str>) -> anyhow::Result<(GrpcGuard, Arc<GrpcLink>)> {
        let url = RecordingTarget::connect_url(url);
        Self::probe(&url).map_err(|err| {
            ViewerUnavailable(format!(
                "no Rerun viewer answers at {url} ({err}): start one with `rerun` (or use --spawn); {}",
                viewer_install_hint()
            ))
        })?;
        GrpcGuard::connect(&url)
    }

    /// Whether an HTTP/2 (gRPC) server answers at the URL's host and port: it
    /// must accept the connection and answer the HTTP/2 preface with its
    /// SETTINGS frame, as a Rerun viewer does. A port that accepts TCP but
    /// never speaks HTTP/2 is no viewer.
    fn probe(url: &str) -> anyhow::Result<()> {
        use std::io::{Read as _, Write as _};
        let uri: rerun::external::re_uri::ProxyUri = url
            .parse()
            .map_err(|err| anyhow::anyhow!("not a Rerun viewer URL: {err}"))?;
        let host_port = format!("{}:{}", uri.origin.format_host(), uri.origin.port);
        let addrs: Vec<_> = host_port
            .to_socket_addrs()
            .with_context(|| format!("cannot resolve {host_port}"))?
            .collect();
        let mut last = anyhow::anyhow!("{host_port} has no address");
        for addr in addrs {
            let mut stream = match TcpStream::connect_timeout(&addr, Self::PROBE_TIMEOUT) {
                Ok(s) => s,
                Err(err) => {
                    last = err.into();
                    continue;
                }
            };
            // Client preface, then an empty SETTINGS frame (RFC 9113 §3.4).
            const PREFACE: &[u8] = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n\0\0\0\x04\0\0\0\0\0";
            let mut header = [0u8; 9];
            let answered = stream
                .set_read_timeout(Some(Self::PROBE_TIMEOUT))
                .and_then(|()| stream.write_all(PREFACE))
                .and_then(|()| stream.read_exact(&mut header));
            match answered {
                // A frame header: 24-bit length, then the type, 4 = SETTINGS.
                Ok(()) if header[3] == 4 => return Ok(()),
                Ok(()) => last = anyhow::anyhow!("{host_port} does not speak HTTP/2"),
                Err(err) => {
                    last =
                        anyhow::anyhow!("{host_port} accepts connections but does not answer as a gRPC server: {err}")
                }
            }
        }
        Err(last)
    }

    /// Where the recording goes.
    pub fn target(&self) -> &RecordingTarget {
        &self.target
    }

    /// For a spawned viewer: the URL of the viewer that was already running
    /// and received the recording instead of a new one, if that happened.
    pub fn joined_viewer(&self) -> Option<&str> {
        self.joined_viewer.as_deref()
    }

    /// Frames handed to the recording so far.
    pub fn frames(&self) -> u64 {
        self.frames_sent
    }

    fn send(&mut self, msg: WorkerMessage) {
        if let Some(tx) = &self.tx
            && tx.send(msg).is_err()
        {
            // The worker stopped on an error; `finish` reports it.
            self.tx = None;
        }
    }

    fn send_block(&mut self) {
        if self.block.is_empty() {
            return;
        }
        let operators = self.block.operator_count;
        let recycled = match self.recycled.try_recv() {
            Ok(block) => Some(block),
            // All blocks are out: wait for the worker (unless it has stopped).
            Err(_) if self.blocks_made >= Self::POOL_BLOCKS && self.tx.is_some() => self.recycled.recv().ok(),
            Err(_) => None,
        };
        let fresh = match recycled {
            Some(block) if block.operator_count == operators => block,
            _ => {
                self.blocks_made += 1;
                Self::fresh_block(operators)
            }
        };
        let block = std::mem::replace(&mut self.block, fresh);
        self.frames_sent += block.len() as u64;
        self.send(WorkerMessage::Block(block));
        self.block_started = Instant::now();
    }

    fn fresh_block(operators: usize) -> FrameBlock {
        let entries = (Self::BLOCK_FRAMES * operators.max(1)).min(Self::BLOCK_OPERATOR_FRAMES + operators);
        FrameBlock::with_capacity(operators, Self::BLOCK_FRAMES, entries)
    }

    fn block_is_full(&self) -> bool {
        let frames = self.block.len();
        let latency = if self.target.is_live() {
            Self::LIVE_LATENCY
        } else {
            Self::FILE_LATENCY
        };
        frames >= Self::BLOCK_FRAMES
            || self.block.entries.len() >= Self::BLOCK_OPERATOR_FRAMES
            || (frames.is_multiple_of(16) && self.block_started.elapsed() >= latency)
    }

    /// Sends what is left, waits for the recording thread, and closes the
    /// stream: a file gets its footer and is renamed into place; a live
    /// viewer gets everything flushed. A viewer that was lost during the run
    /// gives [`ViewerUnavailable`].
    pub fn finish(mut self) -> anyhow::Result<()> {
        self.send_block();
        self.tx = None;
        let worker = self.worker.take().context("the recording was already finished")?;
        let frames = match worker.join() {
            Ok(result) => result.with_context(|| format!("the recording to {} failed", self.target))?,
            Err(_) => anyhow::bail!(
                "the recording thread stopped unexpectedly; the recording to {} is lost",
                self.target
            ),
        };
        if let Some(rrd) = self.rrd.take() {
            rrd.finish()?;
        }
        if let Some(link) = self.grpc.take() {
            let url = link.url().to_owned();
            let outcome = link.wait_finished(GrpcGuard::FLUSH_TIMEOUT + Duration::from_secs(5));
            let dropped = link.dropped();
            let lost = |why: String| -> anyhow::Error {
                ViewerUnavailable(format!(
                    "the Rerun viewer at {url} {why}: {dropped} of {} messages ({frames} frames) did not arrive; \
                     save the run with --rrd FILE to keep it",
                    dropped + link.forwarded()
                ))
                .into()
            };
            match outcome {
                _ if !link.connected() => {
                    return Err(ViewerUnavailable(format!(
                        "the Rerun viewer at {url} never accepted the recording; {}",
                        viewer_install_hint()
                    ))
                    .into());
                }
                None => return Err(lost("stopped taking data".to_owned())),
                Some(Err(err)) => return Err(lost(format!("was lost during the run ({err})"))),
                Some(Ok(())) if dropped > 0 || link.stalled() => {
                    return Err(lost("was lost during the run".to_owned()));
                }
                Some(Ok(())) => {}
            }
        }
        Ok(())
    }
}

impl FrameSink for RerunSink {
    fn begin(&mut self, scenario: &ResolvedScenario) {
        self.block = Self::fresh_block(scenario.operators.len());
        self.blocks_made = 1;
        self.block_started = Instant::now();
        self.send(WorkerMessage::Begin(Box::new(StaticScene::of(scenario))));
    }

    fn frame(&mut self, frame: &Frame) {
        if !self.options.every_step_during_contact && !frame.on_output_rate {
            return;
        }
        let block = &mut self.block;
        let every_step = self.options.every_step_during_contact;
        self.triage.step(frame, |f, operators, lively| {
            if every_step || f.on_output_rate {
                block.push(f, operators, lively);
            }
        });
        if self.block_is_full() {
            self.send_block();
        }
    }

    fn event(&mut self, event: &Event) {
        self.block.events.push(event.clone());
    }

    fn every_step_during_contact(&self) -> bool {
        self.options.every_step_during_contact
    }

    fn every_step(&self) -> bool {
        self.options.every_step_during_contact && self.options.pre_roll_secs > 0.0
    }

    fn end(&mut self, summary: &Summary) {
        let block = &mut self.block;
        self.triage
            .flush(|f, operators, lively| block.push(f, operators, lively));
        self.send_block();
        self.send(WorkerMessage::End(Box::new(summary.clone())));
    }
}

const _: () = {
    const fn assert_send<T: Send>() {}
    assert_send::<RerunSink>();
};

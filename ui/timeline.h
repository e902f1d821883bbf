#pragma once

#include <QPointer>
#include <QSet>
#include <QString>
#include <QVector>
#include <QWidget>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <utility>

class QLineEdit;
class QScrollBar;
class QSpinBox;

namespace ks::ui {

class TimelineWaveform;

/// One animated field of a lane's item (issue 25): a row of its own under the lane when the lane
/// is expanded, showing only that field's keys.
struct TimelineFieldRow
{
    QString field;     ///< the field's key in the file, as its FieldInfo spells it
    QString label;     ///< what the row header reads ("Strength")
    QVector<int> keys; ///< its keys' frames, ascending
    friend bool operator==(const TimelineFieldRow&, const TimelineFieldRow&) = default;
};

/// What the timeline draws for one keyframe, force or source, or for the scene settings' look or
/// camera, in frames. A keyframe travels from activation to arrival, holds its shape for `hold`
/// frames, then releases over `release` frames. A force lane uses activation/arrival as its active
/// span, a source lane as its emission; they leave hold and release at 0. The look and camera lanes
/// (isScene()) have no span: only their fields' keys, drawn as diamonds across the row.
struct TimelineLane
{
    enum class Kind
    {
        Keyframe,
        Force,
        Source,
        Look,   ///< the scene settings' animated look fields (exposure, size multiplier, glow...)
        Camera, ///< the scene settings' animated camera fields
    };
    /// The ids of the look and camera lanes: they show the settings, no item (new items count up
    /// from 1; a file whose item has one of these ids moves the lane's to the next free id below).
    static constexpr std::uint32_t kLookId = 0xFFFFFFFFu;
    static constexpr std::uint32_t kCameraId = 0xFFFFFFFEu;
    std::uint32_t id = 0; ///< the document item's id (STYLE §4: never an index); `kind` says which list
    QString label; ///< shown in the lane header
    Kind kind = Kind::Keyframe;
    int activation = 0;
    int arrival = 30;
    int hold = 0;
    int release = 0;      ///< 0: the engine's instant release at holdEnd(), drawn as a marker
    bool releases = true; ///< false for keyframes that never hold particles (attribute keyframes)
    /// Whether dragging the activation / arrival edge retimes that end; an edge that does not (a
    /// source's start: its emission keeps its length) moves the whole lane like its body.
    bool startEdge = true;
    bool endEdge = true;
    /// The frames of the item's animated fields' keys (issue 25), ascending: small diamonds along
    /// the lane's bottom (across the middle of a look or camera lane), each dragged on its own
    /// (every field's key of the lane at that frame moves).
    QVector<int> animationKeys;
    /// The item's animated fields, in the inspector's order: the rows an expanded lane shows.
    QVector<TimelineFieldRow> fields;

    /// The look and camera lanes: the scene settings', without a span.
    bool isScene() const { return kind == Kind::Look || kind == Kind::Camera; }
    int holdEnd() const { return arrival + hold; }
    int releaseEnd() const { return arrival + hold + release; }
    friend bool operator==(const TimelineLane&, const TimelineLane&) = default;
};

/// One selected animation key diamond: the lane's item id (ids are unique across kinds), the frame
/// and the field row it is in (its key); an empty field is the lane's own row, whose diamond is
/// every animated field's key of that item at that frame.
struct TimelineKeyRef
{
    TimelineKeyRef() = default;
    TimelineKeyRef(std::uint32_t laneId, int keyFrame, QString fieldKey = {})
        : lane(laneId), frame(keyFrame), field(std::move(fieldKey))
    {
    }
    std::uint32_t lane = 0;
    int frame = 0;
    QString field;
    friend bool operator==(const TimelineKeyRef&, const TimelineKeyRef&) = default;
};

/// A named frame drawn as a flag on the ruler (the document's settings.markers).
struct TimelineMarker
{
    int frame = 0;
    QString name;
    friend bool operator==(const TimelineMarker&, const TimelineMarker&) = default;
};

/// The timeline: a ruler in frames and seconds with a frame box to type a frame, the playhead, the
/// in/out play range, one lane per keyframe/force/source with its activation -> arrival -> hold ->
/// release segments and, under a "Scene" header, one with the look's keys and one with the
/// camera's, grouped by kind under a header row each; a lane with animated fields has a disclosure
/// triangle that expands it into one row per field (view state, kept per lane while the window
/// lives). A click on a row shows its curves in the graph editor (rowSelected). Scrub by dragging the ruler, drag a lane's
/// body to move it, drag a segment edge to retime it, double-click to add a keyframe, Ctrl+wheel
/// to zoom, wheel to scroll the lanes when they do not fit (else to pan), Shift+wheel to pan. The
/// widget owns no document data: it shows lanes it is given and reports edits as signals (a drag
/// ends with `laneEditFinished`, one undo step per gesture).
class Timeline : public QWidget
{
    Q_OBJECT
public:
    explicit Timeline(QWidget* parent = nullptr);

    void setFps(int fps);
    int fps() const { return m_fps; }
    /// Frames are 0 .. frameCount-1.
    void setFrameCount(int frames);
    int frameCount() const { return m_frameCount; }
    void setLanes(const QVector<TimelineLane>& lanes);
    const QVector<TimelineLane>& lanes() const { return m_lanes; }
    /// The soundtrack's waveform, drawn in the ruler behind its ticks (nullptr: none); not owned.
    void setWaveform(TimelineWaveform* waveform);
    /// Frames whose simulation state is cached (drawn as ticks under the ruler).
    void setCachedFrames(const QVector<int>& frames);
    /// Selects the lane of the item with this id (ids are unique across kinds); nullopt: none.
    void setSelectedLane(std::optional<std::uint32_t> id);
    std::optional<std::uint32_t> selectedLane() const { return m_selected; }
    /// The selected lane's field row (its field's key), empty when the lane's own row is selected.
    const QString& selectedField() const { return m_selectedField; }

    int currentFrame() const { return m_current; }
    /// The in/out play range (inclusive); -1/-1 when unset (the whole scene plays).
    int inFrame() const { return m_in; }
    int outFrame() const { return m_out; }
    void setPlayRange(int in, int out);
    /// The markers, ascending by frame, drawn as named flags in the ruler's marker strip; dragging
    /// an edge or a key near one snaps to it.
    void setMarkers(const QVector<TimelineMarker>& markers);
    const QVector<TimelineMarker>& markers() const { return m_markers; }
    /// The marker strip under the ruler's scale (y range) and the flag of marker `i` (widget rect).
    int markerStripTop() const { return kScaleHeight; }
    QRectF markerFlag(int i) const;
    /// The selected marker's frame (clicked last), nullopt when none.
    std::optional<int> selectedMarker() const { return m_selectedMarker; }
    /// Edits the name of the marker at `frame` in place (a line edit over its flag; Enter renames).
    void startRenamingMarker(int frame);
    QLineEdit* markerNameEditor() const { return m_markerEditor; }
    /// The frames a keyframe lane starts, arrives or ends its hold at, ascending, each once.
    QVector<int> keyFrames() const;
    /// The spin box that types a frame (a child in the ruler's corner).
    QSpinBox* frameBox() const { return m_frameBox; }
    QScrollBar* verticalScrollBar() const { return m_vScroll; }
    /// Pixels per frame; zoom changes it, clamped to [0.5, 60].
    double pixelsPerFrame() const { return m_pixelsPerFrame; }
    void setPixelsPerFrame(double ppf);
    /// First visible frame (horizontal pan).
    double firstVisibleFrame() const { return m_firstFrame; }

    /// Widget x of the centre of `frame`, and the frame under a widget x (clamped to the range).
    double frameToX(double frame) const;
    int xToFrame(double x) const;
    /// The centre of animation key diamond `key` of lane `lane`'s own row (field -1) or of its
    /// field row `field` (tests, the painter).
    QPointF animationKeyPoint(int lane, int key, int field = -1) const;
    /// Whether the item's lane shows a row per animated field (the disclosure triangle, U on the
    /// selected lane as in After Effects, the context menu's Show/Hide Animated Fields);
    /// remembered for items whose lanes come and go.
    void setLaneExpanded(std::uint32_t id, bool expanded);
    bool isLaneExpanded(std::uint32_t id) const { return m_expanded.contains(id); }
    /// The disclosure triangle in lane `lane`'s header (empty when it has no animated field).
    QRect disclosureRect(int lane) const;
    /// The selected animation key diamonds (issue 25): a click selects one (Shift or Ctrl+click
    /// adds or removes it), Shift+drag over the lanes box-selects; Delete removes them, Ctrl+C
    /// copies them and Ctrl+V pastes at the playhead (the signals below; the editor makes each one
    /// undo step). Keys gone from the lanes leave the selection.
    const QVector<TimelineKeyRef>& selectedAnimationKeys() const { return m_selectedKeys; }
    void setSelectedAnimationKeys(const QVector<TimelineKeyRef>& keys);
    /// Whether copied keys wait to be pasted (Ctrl+V is then the timeline's, not Edit > Paste's).
    void setKeysCopied(bool copied) { m_keysCopied = copied; }
    /// Geometry helpers used by the tests and the painter.
    int rulerHeight() const { return kRulerHeight; }
    /// Top of lane `lane` (lanes().size(): just below the last row), after the group headers and
    /// the vertical scroll; of its field row `field` when expanded (-1 when not shown).
    int laneTop(int lane) const;
    int fieldRowTop(int lane, int field) const;
    int laneHeight() const { return kLaneHeight; }
    int headerWidth() const { return kHeaderWidth; }

    QSize sizeHint() const override;
    /// Colour of the travel (0), hold (1) and release (2) segments on `palette`.
    static QColor segmentColor(int which, const QPalette& palette);

public slots:
    /// Move the playhead (clamped) and emit currentFrameChanged when it moved.
    void setCurrentFrame(int frame);
    /// In/out at the playhead (an in after the out moves the out along, and the other way round).
    void setInAtCurrent();
    void setOutAtCurrent();
    void clearPlayRange();
    /// The playhead to the next / previous keyFrames() entry; nothing when there is none.
    void goToNextKey();
    void goToPreviousKey();

signals:
    void currentFrameChanged(int frame);
    /// A lane's times changed during a drag (live preview); `finished` is false until release.
    void laneEdited(const ks::ui::TimelineLane& lane, bool finished);
    void laneSelected(const ks::ui::TimelineLane& lane);
    /// A click on a lane's row (`field` empty) or on one of its field rows or their keys (`field`:
    /// its key), after laneSelected: the graph editor shows that row's curves.
    void rowSelected(const ks::ui::TimelineLane& lane, const QString& field);
    void addKeyframeRequested(int frame);
    void deleteLaneRequested(const ks::ui::TimelineLane& lane);
    void playPauseRequested();
    void playRangeChanged(int in, int out);
    /// The user set or cleared the play range (in/out at the playhead, the context menu, Clear):
    /// the document saves it. playRangeChanged also comes when the document's range is shown.
    void playRangeEdited(int in, int out);
    /// Marker edits the user made (the document applies them, one undo step each).
    void markerMoved(int from, int to);
    /// An animation key diamond of `lane` was dragged from frame `from` to `to` (on release), in
    /// the row of `field` (its key; empty: the lane's row, every field's key at `from`).
    void animationKeyMoved(const ks::ui::TimelineLane& lane, const QString& field, int from, int to);
    /// Delete, Ctrl+C and Ctrl+V on the selected animation keys / at the playhead.
    void animationKeysDeleteRequested(const QVector<ks::ui::TimelineKeyRef>& keys);
    void animationKeysCopyRequested(const QVector<ks::ui::TimelineKeyRef>& keys);
    void animationKeysPasteRequested(int frame);
    void markerRenamed(int frame, const QString& name);
    void markerDeleteRequested(int frame);
    void addMarkerRequested(int frame);

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    static constexpr int kScaleHeight = 34;       ///< frame and time labels, ticks
    static constexpr int kMarkerStripHeight = 16; ///< the markers' flags, under the scale
    static constexpr int kRulerHeight = kScaleHeight + kMarkerStripHeight;
    static constexpr double kSnapPixels = 8.0; ///< a dragged edge this close to a marker lands on it
    static constexpr int kLaneHeight = 24;
    static constexpr int kHeaderWidth = 120;
    static constexpr int kEdgeGrab = 5;

    enum class DragPart
    {
        None,
        Scrub,
        Body,
        Activation,
        Arrival,
        HoldEnd,
        ReleaseEnd,
        Marker,       ///< a marker's flag on the ruler
        AnimationKey, ///< one of a lane's animation key diamonds
        KeyBox,       ///< Shift+drag: a box selecting animation keys
    };
    struct Hit
    {
        int lane = -1;
        DragPart part = DragPart::None;
        int key = -1;   ///< AnimationKey: its index in the row's keys
        int field = -1; ///< the field row hit, -1: the lane's own row
    };
    Hit hitTest(QPointF pos) const;
    void applyDrag(int frameDelta);
    /// `delta` moved so that one of `frames` + delta lands on a marker within kSnapPixels, if any.
    int snapToMarkers(int delta, std::initializer_list<int> frames) const;
    int markerAtPoint(QPointF pos) const; ///< index of the flag under pos, -1 when none
    void paintMarkers(class QPainter& p);
    void paintRuler(class QPainter& p);
    void paintLanes(class QPainter& p);
    void ensureVisible(int frame);
    /// The lane whose row or field rows are at y, -1 when none; `field` gets the field row (-1: the
    /// lane's own row).
    int laneAt(double y, int* field = nullptr) const;
    /// Row of each lane and of its shown field rows (group headers take rows too) and the header
    /// rows with their kind.
    void layoutRows();
    void paintFieldRows(class QPainter& p, int lane);
    void paintKeyDiamond(class QPainter& p, QPointF centre, bool selected) const;
    void updateScrollRange();
    int rowTop(int row) const;
    int contentRows() const { return m_rowCount; }

    int m_fps = 30;
    int m_frameCount = 240;
    int m_current = 0;
    double m_pixelsPerFrame = 4.0;
    double m_firstFrame = 0.0;
    QVector<TimelineLane> m_lanes;
    QVector<int> m_cached;
    QPointer<TimelineWaveform> m_waveform;
    std::optional<std::uint32_t> m_selected;
    QString m_selectedField; ///< the selected lane's field row clicked last (empty: the lane's row)
    int m_in = -1;
    int m_out = -1;
    QVector<int> m_laneRow;                                // row of lane i
    QVector<QVector<int>> m_fieldRow;                      // row of field f of lane i, when shown
    int m_rowCount = 0;
    QSet<std::uint32_t> m_expanded;                        // items whose lanes show their fields
    QVector<std::pair<int, TimelineLane::Kind>> m_headers; // (row, kind) of each group header
    QSpinBox* m_frameBox = nullptr;
    bool m_frameBoxTyped = false; // the user is typing a frame: playback leaves the box alone
    QScrollBar* m_vScroll = nullptr;

    DragPart m_drag = DragPart::None;
    int m_dragLane = -1;
    int m_dragKey = -1;
    int m_dragField = -1; ///< AnimationKey: the field row dragged in, -1 the lane's row
    int m_dragStartFrame = 0;
    TimelineLane m_dragOrigin;
    QVector<TimelineMarker> m_markers;
    std::optional<int> m_selectedMarker;
    int m_dragMarkerFrom = -1; ///< Marker drag: the frame it started at
    int m_dragMarkerNow = -1;  ///< ... and where it is shown now
    QLineEdit* m_markerEditor = nullptr;
    int m_renamingMarker = -1;
    QVector<TimelineKeyRef> m_selectedKeys;
    bool m_keysCopied = false;
    QPointF m_boxFrom, m_boxTo; ///< KeyBox: the box's corners (widget coordinates)
    bool isSelected(const TimelineKeyRef& key) const;
    QVector<TimelineKeyRef> keysInBox() const;
};

} // namespace ks::ui

Q_DECLARE_METATYPE(ks::ui::TimelineLane)

// Issue 24: the sprite in the inspector (the scene settings): the kind switched to an image, the
// picture chosen with the file field's "Choose..." button (a real QFileDialog), a random turn typed;
// each one undo step, and the saved document names the picture relative to itself.
#include "document/document.h"
#include "field_editor.h"
#include "file_dialogs.h"
#include "inspector.h"

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QUndoStack>

#include <QtTest>

using namespace ks;

class TestSpriteInspector : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<doc::Document> m_doc;
    std::unique_ptr<ui::Inspector> m_inspector;
    QTemporaryDir m_tmp;

    template <typename W>
    W* find(const QString& name)
    {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete); // rows a change replaced
        return m_inspector->findChild<W*>(name);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        QVERIFY(QDir(m_tmp.path()).mkpath(QStringLiteral("sprites")));
        QImage puff(16, 16, QImage::Format_RGBA8888);
        puff.fill(QColor(255, 255, 255, 128));
        QVERIFY(puff.save(m_tmp.filePath(QStringLiteral("sprites/puff.png"))));
    }

    void init()
    {
        m_doc = std::make_unique<doc::Document>(doc::Scene{});
        m_inspector = std::make_unique<ui::Inspector>(m_doc.get());
        m_inspector->resize(420, 900);
        m_inspector->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_inspector.get()));
        m_inspector->showItem(doc::ItemKind::Settings, 0);
    }

    void cleanup()
    {
        m_inspector.reset();
        m_doc.reset();
    }

    void chooseAnImageSpriteAndSave()
    {
        QUndoStack* undo = m_doc->undoStack();
        // The picture's row shows only for an image sprite.
        QVERIFY(!find<QWidget>(QStringLiteral("field:look.sprite.file")));
        auto* kindEditor = find<QWidget>(QStringLiteral("field:look.sprite.kind"));
        QVERIFY(kindEditor);
        auto* kind = kindEditor->findChild<QComboBox*>();
        QVERIFY(kind);
        const int image = kind->findText(QStringLiteral("Image"));
        QVERIFY2(image >= 0, qPrintable(QString::number(kind->count())));
        kind->setCurrentIndex(image);
        emit kind->activated(image);
        QCOMPARE(m_doc->scene().settings.spriteKind, render::SpriteKind::Image);
        QCOMPARE(undo->count(), 1);

        auto* fileEditor = find<QWidget>(QStringLiteral("field:look.sprite.file"));
        QVERIFY(fileEditor);
        auto* choose = fileEditor->findChild<QPushButton*>(QStringLiteral("chooseFile"));
        QVERIFY(choose);
        const QString picture = m_tmp.filePath(QStringLiteral("sprites/puff.png"));
        bool answered = false;
        testing::answerNextFileDialog([&](QFileDialog* dialog) {
            answered = true;
            testing::chooseInFileDialog(dialog, picture);
        });
        QTest::mouseClick(choose, Qt::LeftButton);
        QVERIFY(answered);
        QCOMPARE(m_doc->scene().settings.spriteImage.file, QFileInfo(picture).absoluteFilePath());
        QCOMPARE(undo->count(), 2);
        auto* line = find<QWidget>(QStringLiteral("field:look.sprite.file"))->findChild<QLineEdit*>();
        QVERIFY(line);
        QCOMPARE(line->text(), QFileInfo(picture).absoluteFilePath());

        auto* jitter = find<QWidget>(QStringLiteral("field:look.sprite.rotationJitter"));
        QVERIFY(jitter);
        auto* jitterBox = qobject_cast<QDoubleSpinBox*>(jitter) ? qobject_cast<QDoubleSpinBox*>(jitter)
                                                               : jitter->findChild<QDoubleSpinBox*>();
        QVERIFY(jitterBox);
        jitterBox->setValue(45.0);
        QCOMPARE(m_doc->scene().settings.spriteRotationJitter, 45.0);
        QCOMPARE(undo->count(), 3);

        // Saved next to the picture's folder: the file is named relative to the document.
        const QString saved = m_tmp.filePath(QStringLiteral("sprite.keyswarm"));
        m_doc->save(saved);
        QFile file(saved);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject sprite = QJsonDocument::fromJson(file.readAll())
                                       .object()[QStringLiteral("settings")]
                                       .toObject()[QStringLiteral("look")]
                                       .toObject()[QStringLiteral("sprite")]
                                       .toObject();
        QCOMPARE(sprite[QStringLiteral("kind")].toString(), QStringLiteral("image"));
        QCOMPARE(sprite[QStringLiteral("file")].toString(), QStringLiteral("sprites/puff.png"));
        QCOMPARE(sprite[QStringLiteral("rotationJitter")].toDouble(), 45.0);
        // The editor's model keeps the absolute file.
        QCOMPARE(m_doc->scene().settings.spriteImage.file, QFileInfo(picture).absoluteFilePath());

        undo->undo(); // the turn
        undo->undo(); // the picture
        QVERIFY(m_doc->scene().settings.spriteImage.file.isEmpty());
        QCOMPARE(find<QWidget>(QStringLiteral("field:look.sprite.file"))->findChild<QLineEdit*>()->text(), QString());
        undo->undo(); // the kind
        QCOMPARE(m_doc->scene().settings.spriteKind, render::SpriteKind::Disc);
        QVERIFY(!find<QWidget>(QStringLiteral("field:look.sprite.file")));
        undo->redo();
        undo->redo();
        QCOMPARE(m_doc->scene().settings.spriteImage.file, QFileInfo(picture).absoluteFilePath());
    }

    void cancellingTheDialogChangesNothing()
    {
        m_doc->undoStack()->clear();
        auto* kind = find<QWidget>(QStringLiteral("field:look.sprite.kind"))->findChild<QComboBox*>();
        const int image = kind->findText(QStringLiteral("Image"));
        kind->setCurrentIndex(image);
        emit kind->activated(image);
        auto* choose = find<QWidget>(QStringLiteral("field:look.sprite.file"))->findChild<QPushButton*>(QStringLiteral("chooseFile"));
        QVERIFY(choose);
        testing::answerNextFileDialog([](QFileDialog* dialog) { dialog->reject(); });
        QTest::mouseClick(choose, Qt::LeftButton);
        QVERIFY(m_doc->scene().settings.spriteImage.file.isEmpty());
        QCOMPARE(m_doc->undoStack()->count(), 1);
    }
};

QTEST_MAIN(TestSpriteInspector)
#include "test_sprite_inspector.moc"

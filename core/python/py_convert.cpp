#include "py_convert.h"

#include "base/interrupt.h"
#include "document/document_error.h"
#include "geometry/shape_error.h"
#include "importers/import_error.h"
#include "sim/validation_error.h"

#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QVariant>

#include <cmath>
#include <cstdio>

namespace ks::python {

py::str toPy(const QString& text)
{
    const QByteArray utf8 = text.toUtf8();
    return py::str(utf8.constData(), static_cast<std::size_t>(utf8.size()));
}

QString toQString(const py::handle& value)
{
    const std::string s = py::str(value);
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

py::object toPython(const QJsonValue& value)
{
    switch (value.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined:
        return py::none();
    case QJsonValue::Bool:
        return py::bool_(value.toBool());
    case QJsonValue::Double: {
        if (value.toVariant().typeId() == QMetaType::LongLong)
            return py::int_(value.toInteger());
        return py::float_(value.toDouble());
    }
    case QJsonValue::String:
        return toPy(value.toString());
    case QJsonValue::Array: {
        py::list out;
        for (const QJsonValue& v : value.toArray())
            out.append(toPython(v));
        return out;
    }
    case QJsonValue::Object: {
        py::dict out;
        const QJsonObject o = value.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            out[toPy(it.key())] = toPython(it.value());
        return out;
    }
    }
    return py::none();
}

QJsonValue toJson(const py::handle& value, const QString& where)
{
    if (value.is_none())
        return QJsonValue(QJsonValue::Null);
    if (py::isinstance<py::bool_>(value))
        return value.cast<bool>();
    if (py::isinstance<py::str>(value))
        return toQString(value);
    if (py::isinstance<py::int_>(value) || (py::hasattr(value, "__index__") && !py::isinstance<py::float_>(value)
                                             && !py::hasattr(value, "__len__"))) {
        // Whole numbers beyond 64 bits are no field's value: said as out of range by the reader.
        const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
        if (!i)
            throw py::error_already_set();
        int overflow = 0;
        const long long v = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
        if (overflow != 0)
            return static_cast<double>(PyLong_AsDouble(i.ptr()));
        return static_cast<qint64>(v);
    }
    if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) {
        if (py::isinstance<py::float_>(value) || !py::hasattr(value, "__len__"))
            return value.cast<double>();
    }
    if (py::isinstance<py::dict>(value)) {
        QJsonObject o;
        for (const auto& [k, v] : value.cast<py::dict>()) {
            if (!py::isinstance<py::str>(k))
                throw py::type_error((where + QStringLiteral(": keys must be strings")).toStdString());
            o.insert(toQString(k), toJson(v, where + QLatin1Char('.') + toQString(k)));
        }
        return o;
    }
    if (py::isinstance<py::sequence>(value) || py::hasattr(value, "__iter__")) {
        QJsonArray a;
        int i = 0;
        for (const py::handle item : py::iter(value))
            a.append(toJson(item, QStringLiteral("%1[%2]").arg(where).arg(i++)));
        return a;
    }
    throw py::type_error((where + QStringLiteral(": a %1 is no field value (expected a number, bool, str, "
                                                 "list or dict)")
                                      .arg(toQString(py::type::of(value).attr("__name__"))))
                             .toStdString());
}

void registerErrors(py::module_& m)
{
    static py::exception<doc::DocumentError> documentError(m, "DocumentError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const doc::DocumentError& e) {
            const QString text = e.path().isEmpty() ? e.message() : e.path() + QStringLiteral(": ") + e.message();
            PyErr_SetString(documentError.ptr(), text.toUtf8().constData());
        } catch (const sim::ValidationError& e) {
            PyErr_SetString(documentError.ptr(), e.what());
        } catch (const importers::ImportError& e) {
            PyErr_SetString(documentError.ptr(), e.what());
        } catch (const geometry::ShapeError& e) {
            PyErr_SetString(documentError.ptr(), e.what());
        } catch (const base::Interrupted&) {
            PyErr_SetNone(PyExc_KeyboardInterrupt);
        }
    });
}

namespace {

QtMessageHandler g_previousHandler = nullptr;

/// Qt's messages as they were, except the offscreen platform's harmless note that XDG_RUNTIME_DIR
/// is unset, which every script on a server would print (the command line drops it too).
void messageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
        return;
    if (g_previousHandler) {
        g_previousHandler(type, context, message);
    } else {
        std::fputs((qFormatLogMessage(type, context, message) + QLatin1Char('\n')).toLocal8Bit().constData(), stderr);
    }
}

} // namespace

void ensureApplication()
{
    if (QCoreApplication::instance())
        return;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    g_previousHandler = qInstallMessageHandler(messageHandler);
    static int argc = 1;
    static char name[] = "keyswarm-python";
    static char* argv[] = {name, nullptr};
    // Never destroyed: it must outlive every Qt object a script keeps, up to the process's exit.
    new QGuiApplication(argc, argv);
}

} // namespace ks::python

#include "dv/sample/phonetics.h"

#include "dv/core/error.h"
#include "dv/io/textcodec.h"
#include "sampledata.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace dv::sample {

const std::vector<std::string> &builtinSentences()
{
    static const std::vector<std::string> sentences = [] {
        std::vector<std::string> out;
        for (std::string_view line : io::splitLines(kSentencesText)) {
            line = io::trim(line);
            if (line.empty() || line.front() == '#')
                continue;
            out.emplace_back(line);
        }
        return out;
    }();
    return sentences;
}

const std::vector<SpokenSentence> &shippedSpeech()
{
    static const std::vector<SpokenSentence> speech =
        parseSpokenLabels(kFestivalPhonesText, "tests/data/sample/festival-phones.txt");
    return speech;
}

std::vector<SpokenSentence> parseSpokenLabels(std::string_view text, const std::string &fileName)
{
    std::vector<SpokenSentence> out;
    int lineNo = 0;
    for (std::string_view line : io::splitLines(text)) {
        ++lineNo;
        line = io::trim(line);
        if (line.empty() || line.front() == '#')
            continue;
        const auto fields = io::splitFields(line);
        if (fields[0] == "S") {
            long long index = 0;
            if (fields.size() < 2 || !io::parseInteger(fields[1], &index))
                throw Error(fileName, lineNo, "expected \"S index text\"");
            SpokenSentence s;
            s.index = int(index);
            const std::size_t textStart = line.find(fields[1]) + fields[1].size();
            s.text = std::string(io::trim(line.substr(textStart)));
            out.push_back(std::move(s));
            continue;
        }
        if (out.empty())
            throw Error(fileName, lineNo, "a phone or word before the first sentence line \"S ...\"");
        SpokenSentence &s = out.back();
        double end = 0;
        if (fields.size() < 3 || !io::parseNumber(fields[2], &end))
            throw Error(fileName, lineNo, "expected \"P label end stress\" or \"W word end\"");
        if (fields[0] == "P") {
            long long stress = -1;
            if (fields.size() >= 4 && !io::parseInteger(fields[3], &stress))
                throw Error(fileName, lineNo, "the stress \"" + std::string(fields[3]) + "\" is not a number");
            const double start = s.phones.empty() ? 0.0 : s.phones.back().end;
            if (end <= start)
                throw Error(fileName, lineNo, "phone \"" + std::string(fields[1]) + "\" ends before it starts");
            s.phones.push_back({std::string(fields[1]), start, end, int(stress)});
        } else if (fields[0] == "W") {
            s.words.push_back({std::string(fields[1]), 0.0, end});
        } else {
            throw Error(fileName, lineNo, "unknown line type \"" + std::string(fields[0]) + "\"");
        }
    }
    // Word starts: where the first phone after the previous word (not a pause) starts.
    for (SpokenSentence &s : out) {
        double previous = 0;
        for (SpokenWord &w : s.words) {
            double start = previous;
            for (const PhoneSegment &p : s.phones) {
                if (p.end > previous + 1e-9) {
                    if (p.label != "pau") {
                        start = std::max(previous, p.start);
                        break;
                    }
                }
            }
            w.start = std::min(start, w.end);
            previous = w.end;
        }
    }
    return out;
}

std::string formatSpokenLabels(const std::vector<SpokenSentence> &sentences)
{
    std::string out;
    for (const SpokenSentence &s : sentences) {
        out += "S " + std::to_string(s.index) + " " + s.text + "\n";
        for (const PhoneSegment &p : s.phones)
            out += "P " + p.label + " " + io::formatNumber(p.end) + " " + std::to_string(p.stress) + "\n";
        for (const SpokenWord &w : s.words)
            out += "W " + w.text + " " + io::formatNumber(w.end) + "\n";
    }
    return out;
}

SpokenSentence stretched(const SpokenSentence &sentence, double factor)
{
    SpokenSentence s = sentence;
    for (PhoneSegment &p : s.phones) {
        p.start *= factor;
        p.end *= factor;
    }
    for (SpokenWord &w : s.words) {
        w.start *= factor;
        w.end *= factor;
    }
    return s;
}

namespace {

std::string findOnPath(const std::string &program)
{
    const char *path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(ss, dir, ':')) {
        const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
        if (::access(candidate.c_str(), X_OK) == 0)
            return candidate.string();
    }
    return {};
}

// Runs argv[0] with the arguments, stdout and stderr into `log`, no shell. Returns the
// exit status, or -1 when it could not be started.
int run(const std::vector<std::string> &argv, const std::filesystem::path &log)
{
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    std::vector<char *> args;
    for (const std::string &a : argv)
        args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        return -1;
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR)
            return -1;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string schemeString(std::string_view s)
{
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string readLog(const std::filesystem::path &log)
{
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    if (text.size() > 600)
        text = text.substr(text.size() - 600);
    return text;
}

class TempFolder
{
public:
    TempFolder()
    {
        std::string templ = (std::filesystem::temp_directory_path() / "dvfestival-XXXXXX").string();
        if (!::mkdtemp(templ.data()))
            throw Error(std::string("cannot make a temporary folder for Festival: ") + std::strerror(errno));
        mPath = templ;
    }
    ~TempFolder()
    {
        std::error_code ec;
        std::filesystem::remove_all(mPath, ec);
    }
    const std::filesystem::path &path() const { return mPath; }

private:
    std::filesystem::path mPath;
};

} // namespace

FestivalStatus findFestival()
{
    FestivalStatus st;
    st.program = findOnPath("festival");
    if (st.program.empty()) {
        st.problem = "Festival is not installed (no 'festival' on PATH); install the Debian packages festival, "
                     "festvox-kallpc16k and festlex-cmu (packaging/install-deps.sh does)";
        return st;
    }
    TempFolder tmp;
    const auto script = tmp.path() / "probe.scm";
    {
        std::ofstream out(script);
        out << "(voice_kal_diphone)\n(format t \"dv-ok\\n\")\n";
    }
    const auto log = tmp.path() / "probe.log";
    const int rc = run({st.program, "-b", script.string()}, log);
    const std::string text = readLog(log);
    if (rc != 0 || text.find("dv-ok") == std::string::npos) {
        st.problem = "Festival cannot use the kal_diphone voice (install festvox-kallpc16k and festlex-cmu): " + text;
        return st;
    }
    st.available = true;
    return st;
}

std::vector<SpokenSentence> runFestival(const std::vector<FestivalRequest> &requests, const ProgressCallback &progress)
{
    const FestivalStatus festival = findFestival();
    if (!festival.available)
        throw Error(festival.problem);
    TempFolder tmp;
    std::vector<SpokenSentence> out;
    constexpr std::size_t kBatch = 16;
    for (std::size_t first = 0; first < requests.size(); first += kBatch) {
        reportProgress(progress, double(first) / double(requests.size()), "Festival");
        const std::size_t last = std::min(requests.size(), first + kBatch);
        const auto script = tmp.path() / "speak.scm";
        const auto labels = tmp.path() / "labels.txt";
        {
            std::ofstream s(script);
            s << "(voice_kal_diphone)\n"
                 "(set! dvout (fopen " << schemeString(labels.string()) << " \"w\"))\n"
                 "(define (dv-say idx text stretch wav)\n"
                 "  (Parameter.set 'Duration_Stretch stretch)\n"
                 "  (let ((utt (utt.synth (eval (list 'Utterance 'Text text)))))\n"
                 "    (format dvout \"S %d %s\\n\" idx text)\n"
                 "    (mapcar (lambda (seg) (format dvout \"P %s %s %s\\n\" (item.name seg) (item.feat seg \"end\")\n"
                 "        (if (string-equal (item.name seg) \"pau\") \"-1\" (item.feat seg \"R:SylStructure.parent.stress\"))))\n"
                 "      (utt.relation.items utt 'Segment))\n"
                 "    (mapcar (lambda (w) (format dvout \"W %s %s\\n\" (item.name w) (item.feat w \"word_end\")))\n"
                 "      (utt.relation.items utt 'Word))\n"
                 "    (if (not (string-equal wav \"\")) (utt.save.wave utt wav 'riff))))\n";
            for (std::size_t i = first; i < last; ++i) {
                const FestivalRequest &r = requests[i];
                s << "(dv-say " << r.index << " " << schemeString(r.text) << " " << io::formatNumber(r.durationStretch)
                  << " " << schemeString(r.wav.string()) << ")\n";
            }
            s << "(fclose dvout)\n";
        }
        const auto log = tmp.path() / "festival.log";
        const int rc = run({festival.program, "-b", script.string()}, log);
        if (rc != 0)
            throw Error("Festival failed (exit status " + std::to_string(rc) + "): " + readLog(log));
        std::vector<SpokenSentence> batch = parseSpokenLabels(io::readFileBytes(labels), labels.string());
        if (batch.size() != last - first)
            throw Error("Festival spoke " + std::to_string(batch.size()) + " of " + std::to_string(last - first) +
                        " sentences: " + readLog(log));
        for (SpokenSentence &b : batch)
            out.push_back(std::move(b));
    }
    reportProgress(progress, 1.0, "Festival");
    return out;
}

} // namespace dv::sample

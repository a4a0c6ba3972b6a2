<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <source>Point clouds and meshes (*.ply *.xyz *.pts *.txt *.csv *.pcd *.off *.noff *.coff *.obj *.stl);;All files (*)</source>
        <translation>点云和网格 (*.ply *.xyz *.pts *.txt *.csv *.pcd *.off *.noff *.coff *.obj *.stl);;所有文件 (*)</translation>
    </message>
    <message>
        <source>SymSkel sessions (*.symskel)</source>
        <translation>SymSkel 会话 (*.symskel)</translation>
    </message>
    <message>
        <source>%1 votes</source>
        <translation>%1 票</translation>
    </message>
    <message>
        <source>threshold %1 × max = %2 votes</source>
        <translation>阈值 %1 × 最大值 = %2 票</translation>
    </message>
    <message>
        <source>log scale</source>
        <translation>对数刻度</translation>
    </message>
    <message>
        <source>Skeletons (*.cg *.obj *.ply *.txt *.polylines.txt *.swc *.tgf *.skeleton *.skel *.csv *.json);;All files (*)</source>
        <translation>骨架 (*.cg *.obj *.ply *.txt *.polylines.txt *.swc *.tgf *.skeleton *.skel *.csv *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Ground-truth symmetric maps (*.vts *.txt);;All files (*)</source>
        <translation>真值对称映射 (*.vts *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>symmetric pair</source>
        <translation>对称节点对</translation>
    </message>
    <message>
        <source>selected pair</source>
        <translation>选中的节点对</translation>
    </message>
    <message>
        <source>selected node</source>
        <translation>选中的节点</translation>
    </message>
    <message>
        <source>branch</source>
        <translation>分支</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>SymSkel Studio: skeleton-based intrinsic symmetry detection on point clouds (Jiang et al. 2013)</source>
        <translation>SymSkel Studio：基于骨架的点云内蕴对称检测（Jiang 等，2013）</translation>
    </message>
    <message>
        <source>Point cloud or mesh to open.</source>
        <translation>要打开的点云或网格。</translation>
    </message>
    <message>
        <source>Its curve skeleton.</source>
        <translation>其曲线骨架。</translation>
    </message>
    <message>
        <source>Parameter file (JSON).</source>
        <translation>参数文件（JSON）。</translation>
    </message>
    <message>
        <source>Session to open (.symskel).</source>
        <translation>要打开的会话（.symskel）。</translation>
    </message>
    <message>
        <source>Save a screenshot of the window (PNG) when done.</source>
        <translation>完成后保存窗口截图（PNG）。</translation>
    </message>
    <message>
        <source>Window size, e.g. 1600x1000.</source>
        <translation>窗口大小，例如 1600x1000。</translation>
    </message>
    <message>
        <source>Quit when done (non-zero exit on failure).</source>
        <translation>完成后退出（失败时返回非零退出码）。</translation>
    </message>
    <message>
        <source>Interface language, e.g. zh_CN or en.</source>
        <translation>界面语言，例如 zh_CN 或 en。</translation>
    </message>
    <message>
        <source>Do not offer to recover an autosaved session.</source>
        <translation>不提示恢复自动保存的会话。</translation>
    </message>
    <message>
        <source>Files to open (clouds, skeletons, sessions).</source>
        <translation>要打开的文件（点云、骨架、会话）。</translation>
    </message>
    <message>
        <source>%1: no such file (--%2)</source>
        <translation>%1：文件不存在（--%2）</translation>
    </message>
    <message>
        <source>--size %1: expected WIDTHxHEIGHT, e.g. 1600x1000 (320x240 to 8192x8192)</source>
        <translation>--size %1：应为 宽x高，例如 1600x1000（320x240 至 8192x8192）</translation>
    </message>
    <message>
        <source>Load parameters %1</source>
        <translation>加载参数 %1</translation>
    </message>
    <message>
        <source>Also save each panel alone as DIR/&lt;panel&gt;.png when done (documentation).</source>
        <translation>完成后另将每个面板单独保存为 DIR/&lt;panel&gt;.png（用于文档）。</translation>
    </message>
    <message>
        <source>timed out</source>
        <translation>超时</translation>
    </message>
    <message>
        <source>the detection did not finish</source>
        <translation>检测未完成</translation>
    </message>
    <message>
        <source>Run the detection and wait for it (extracting a skeleton first if none is given).</source>
        <translation>运行检测并等待其完成（未给出骨架时先提取骨架）。</translation>
    </message>
    <message>
        <source>--run needs a cloud (--cloud or --session)</source>
        <translation>--run 需要点云（--cloud 或 --session）</translation>
    </message>
    <message>
        <source>Ground-truth symmetric map of the cloud (X.vts with X.sym.vts, or a partner list): the Evaluation panel scores the detection, points are coloured by their error.</source>
        <translation>点云的真值对称映射（X.vts 及 X.sym.vts，或对称点列表）：“评估”面板为检测结果评分，各点按误差着色。</translation>
    </message>
    <message>
        <source>A hole of the scan for --complete, sphere:X,Y,Z,R in the cloud&apos;s units (repeatable).</source>
        <translation>供 --complete 使用的扫描孔洞，sphere:X,Y,Z,R，单位与点云相同（可重复）。</translation>
    </message>
    <message>
        <source>Fill the --hole regions from their symmetric counterparts (Completion panel: preview, then accept), after the detection.</source>
        <translation>检测完成后，用对称部位填补 --hole 指定的区域（“补全”面板：先预览，再接受）。</translation>
    </message>
    <message>
        <source>--hole %1: expected sphere:X,Y,Z,R (R &gt; 0)</source>
        <translation>--hole %1：应为 sphere:X,Y,Z,R（R &gt; 0）</translation>
    </message>
    <message>
        <source>--hole is used by --complete</source>
        <translation>--hole 需与 --complete 一起使用</translation>
    </message>
    <message>
        <source>Print the 3D view&apos;s frame times: N frames turning once around, N still.</source>
        <translation>打印三维视图的帧时间：旋转一周的 N 帧，以及静止的 N 帧。</translation>
    </message>
    <message>
        <source>--frame-times %1: expected a frame count from 1 to 10000</source>
        <translation>--frame-times %1：应为 1 到 10000 之间的帧数</translation>
    </message>
    <message>
        <source>Inspect this cloud point when done, as a click on it would (its partner, error).</source>
        <translation>完成后查看此点云点，如同单击该点（其对称点、误差）。</translation>
    </message>
    <message>
        <source>Measure the distance between two cloud points when done.</source>
        <translation>完成后测量两个点云点之间的距离。</translation>
    </message>
    <message>
        <source>--inspect %1: expected a point index (0, 1, …)</source>
        <translation>--inspect %1：应为点的索引（0, 1, …）</translation>
    </message>
    <message>
        <source>--measure %1: expected two point indices, A,B</source>
        <translation>--measure %1：应为两个点的索引，A,B</translation>
    </message>
    <message>
        <source>point %1: the cloud has %2 points (--inspect, --measure)</source>
        <translation>点 %1：点云只有 %2 个点（--inspect、--measure）</translation>
    </message>
    <message>
        <source>Save the 3D view alone (PNG) when done: see --scale, --transparent.</source>
        <translation>完成后单独保存三维视图（PNG）：参见 --scale、--transparent。</translation>
    </message>
    <message>
        <source>--view-screenshot at N times the view&apos;s size (1 to 4, default 1).</source>
        <translation>--view-screenshot 的尺寸为视图的 N 倍（1 到 4，默认 1）。</translation>
    </message>
    <message>
        <source>--view-screenshot without its background (PNG with alpha).</source>
        <translation>--view-screenshot 不含背景（带 alpha 通道的 PNG）。</translation>
    </message>
    <message>
        <source>--scale %1: expected 1, 2, 3 or 4</source>
        <translation>--scale %1：应为 1、2、3 或 4</translation>
    </message>
    <message>
        <source>--scale and --transparent are used by --view-screenshot</source>
        <translation>--scale 和 --transparent 需与 --view-screenshot 一起使用</translation>
    </message>
    <message>
        <source>With --complete (and --run): also find the holes from the symmetry, as the Completion panel&apos;s Find Holes does, and fill them.</source>
        <translation>与 --complete（及 --run）一起使用：还根据对称性查找孔洞（同补全面板的“查找孔洞”），并填补它们。</translation>
    </message>
    <message>
        <source>--complete needs at least one --hole sphere:X,Y,Z,R or --find-holes</source>
        <translation>--complete 需要至少一个 --hole sphere:X,Y,Z,R 或 --find-holes</translation>
    </message>
    <message>
        <source>--find-holes is used with --run and --complete</source>
        <translation>--find-holes 需与 --run 和 --complete 一起使用</translation>
    </message>
    <message>
        <source>After the run, change a numeric parameter step by step as its slider would and print each step&apos;s time from the change to the first frame showing its result.</source>
        <translation>运行后，像拖动滑块一样逐步改变一个数值参数，并输出每一步从改变到显示其结果的第一帧所用的时间。</translation>
    </message>
    <message>
        <source>--bench-tuning is used with --run</source>
        <translation>--bench-tuning 需与 --run 一起使用</translation>
    </message>
</context>
<context>
    <name>symskel::gui::ClustersPanel</name>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Export the SFE scatter or the spectrum plot as PNG or SVG</source>
        <translation>将 SFE 散点图或谱图导出为 PNG 或 SVG</translation>
    </message>
    <message>
        <source>SFE scatter…</source>
        <translation>SFE 散点图…</translation>
    </message>
    <message>
        <source>Spectrum plot…</source>
        <translation>谱图…</translation>
    </message>
    <message>
        <source>Symmetry regions</source>
        <translation>对称区域</translation>
    </message>
    <message>
        <source>Region</source>
        <translation>区域</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Partner</source>
        <translation>对应区域</translation>
    </message>
    <message>
        <source>Cluster</source>
        <translation>聚类</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>Share</source>
        <translation>占比</translation>
    </message>
    <message>
        <source>Self-symmetric, or one of a pair of mutually symmetric regions</source>
        <translation>自对称，或一对相互对称区域中的一个</translation>
    </message>
    <message>
        <source>Share of all samples</source>
        <translation>占全部样本的比例</translation>
    </message>
    <message>
        <source>SFE component on the horizontal axis: λᵢᵗ ψᵢ (paper §3.6)</source>
        <translation>横轴上的 SFE 分量：λᵢᵗ ψᵢ（论文 §3.6）</translation>
    </message>
    <message>
        <source>SFE component on the vertical axis: λᵢᵗ ψᵢ (paper §3.6)</source>
        <translation>纵轴上的 SFE 分量：λᵢᵗ ψᵢ（论文 §3.6）</translation>
    </message>
    <message>
        <source>Colour the samples by their SFE cluster or by their symmetry region</source>
        <translation>按 SFE 聚类或对称区域为样本着色</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>适应窗口</translation>
    </message>
    <message>
        <source>Zoom to all samples (also: double click)</source>
        <translation>缩放以显示全部样本（也可双击）</translation>
    </message>
    <message>
        <source>Principal axes</source>
        <translation>主轴</translation>
    </message>
    <message>
        <source>SFE components</source>
        <translation>SFE 分量</translation>
    </message>
    <message>
        <source>The principal axes of the SFE rows as k-means clusters them</source>
        <translation>k-means 聚类所用的 SFE 行向量主轴</translation>
    </message>
    <message>
        <source>The SFE coordinates λᵢᵗ ψᵢ themselves (paper §3.6)</source>
        <translation>SFE 坐标 λᵢᵗ ψᵢ 本身（论文 §3.6）</translation>
    </message>
    <message>
        <source>Axes:</source>
        <translation>坐标轴：</translation>
    </message>
    <message>
        <source>Colour:</source>
        <translation>颜色：</translation>
    </message>
    <message>
        <source>x:</source>
        <translation>x：</translation>
    </message>
    <message>
        <source>y:</source>
        <translation>y：</translation>
    </message>
    <message>
        <source>Drag: lasso selection · Click: pick a sample · Shift: add to the selection · Wheel: zoom · Right or middle drag: pan · Double click: fit</source>
        <translation>拖动：套索选择 · 单击：选取样本 · Shift：添加到选择 · 滚轮：缩放 · 右键或中键拖动：平移 · 双击：适应窗口</translation>
    </message>
    <message>
        <source>Embedding (SFE)</source>
        <translation>嵌入（SFE）</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation>谱</translation>
    </message>
    <message>
        <source>The samples in two components of the symmetry factored embedding (§3.6)</source>
        <translation>样本在对称因子嵌入（SFE）两个分量上的分布（§3.6）</translation>
    </message>
    <message>
        <source>The eigenvalues and the criterion behind the automatic cluster count (§3.6)</source>
        <translation>特征值及自动确定聚类数所依据的准则（§3.6）</translation>
    </message>
    <message>
        <source>Diffusion time t</source>
        <translation>扩散时间 t</translation>
    </message>
    <message>
        <source>Kernel width σ</source>
        <translation>核宽度 σ</translation>
    </message>
    <message>
        <source>Neighbours k</source>
        <translation>近邻数 k</translation>
    </message>
    <message>
        <source>Eigenpairs n</source>
        <translation>特征对数 n</translation>
    </message>
    <message>
        <source>Automatic (self-tuning)</source>
        <translation>自动（自调节）</translation>
    </message>
    <message>
        <source>Automatic (eigengap)</source>
        <translation>自动（特征间隙）</translation>
    </message>
    <message>
        <source>Manual</source>
        <translation>手动</translation>
    </message>
    <message>
        <source>Cluster count</source>
        <translation>聚类数</translation>
    </message>
    <message>
        <source>pair</source>
        <translation>成对</translation>
    </message>
    <message>
        <source>self</source>
        <translation>自对称</translation>
    </message>
    <message>
        <source>%1 samples in no region</source>
        <translation>%1 个样本不属于任何区域</translation>
    </message>
    <message>
        <source>No result: load a cloud and its skeleton, then run.</source>
        <translation>无结果：请加载点云及其骨架，然后运行。</translation>
    </message>
    <message>
        <source>Computing… (showing the previous clusters)</source>
        <translation>计算中…（显示上一次的聚类）</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>计算中…</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; clusters, &lt;b&gt;%2&lt;/b&gt; regions</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; 个聚类，&lt;b&gt;%2&lt;/b&gt; 个区域</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>计算中…</translation>
    </message>
    <message>
        <source>All %1 samples plotted.</source>
        <translation>已绘制全部 %1 个样本。</translation>
    </message>
    <message>
        <source>Cluster count: %1</source>
        <translation>聚类数：%1</translation>
    </message>
    <message>
        <source>Export SFE scatter</source>
        <translation>导出 SFE 散点图</translation>
    </message>
    <message>
        <source>Export spectrum plot</source>
        <translation>导出谱图</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG 图像 (*.png);;SVG 矢量图 (*.svg)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <source>Could not write %1</source>
        <translation>无法写入 %1</translation>
    </message>
    <message>
        <source>%1 pairs, %2 self-symmetric</source>
        <translation>%1 对成对区域，%2 个自对称区域</translation>
    </message>
    <message>
        <source>%1 of %2 samples have no SFE coordinates (not plotted)</source>
        <translation>%2 个样本中有 %1 个没有 SFE 坐标（未绘制）</translation>
    </message>
    <message>
        <source>SCM samples (0: all)</source>
        <translation>SCM 样本数（0：全部）</translation>
    </message>
    <message>
        <source>Constant on each connected part of the SCM (eigenvalue 1)</source>
        <translation>在 SCM 的每个连通部分上为常数（特征值 1）</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>置信度</translation>
    </message>
    <message>
        <source>The estimated rate of the region&apos;s samples, from how well the map keeps their neighbour distances (below the warning level in red)</source>
        <translation>该区域样本的估计正确率，依据映射保持其邻域距离的程度（低于警告阈值时显示为红色）</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>轨道</translation>
    </message>
    <message>
        <source>The orbit the region belongs to: the SFE clusters of one kind that touch, merged</source>
        <translation>区域所属的轨道：同类且相接的 SFE 聚类合并而成</translation>
    </message>
    <message>
        <source>Merge touching clusters</source>
        <translation>合并相接的聚类</translation>
    </message>
    <message>
        <source>Touching share</source>
        <translation>相接比例</translation>
    </message>
    <message>
        <source>Smallest orbit</source>
        <translation>最小轨道</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>The SCM&apos;s, the spectral analysis&apos;s and the regions&apos; parameters (§3.5, §3.6)</source>
        <translation>SCM、谱分析与区域的参数（§3.5、§3.6）</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; orbits (from %2 spectral clusters), &lt;b&gt;%3&lt;/b&gt; regions</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; 个轨道（由 %2 个谱聚类得到），&lt;b&gt;%3&lt;/b&gt; 个区域</translation>
    </message>
</context>
<context>
    <name>symskel::gui::CompletionPanel</name>
    <message>
        <source>Settings (§4.6)</source>
        <translation>设置（§4.6）</translation>
    </message>
    <message>
        <source>Blend σ</source>
        <translation>混合 σ</translation>
    </message>
    <message>
        <source>Plane window</source>
        <translation>镜面拟合窗口</translation>
    </message>
    <message>
        <source>ICP</source>
        <translation>ICP</translation>
    </message>
    <message>
        <source>Keep distance</source>
        <translation>保留距离</translation>
    </message>
    <message>
        <source>Thinning</source>
        <translation>稀疏化</translation>
    </message>
    <message>
        <source>Holes</source>
        <translation>孔洞</translation>
    </message>
    <message>
        <source>Brush radius</source>
        <translation>画笔半径</translation>
    </message>
    <message>
        <source> % of the diagonal</source>
        <translation> % 对角线</translation>
    </message>
    <message>
        <source>The brush paints the points within this distance of the point under the cursor</source>
        <translation>画笔会涂选光标下的点周围此距离内的所有点</translation>
    </message>
    <message>
        <source>Paint the points around a hole (or on it) in the 3D view: drag with the brush, Shift+drag erases, Ctrl+drag selects the points in a rectangle. Each hole is filled from its symmetric counterpart.</source>
        <translation>在三维视图中涂选孔洞周围（或孔洞上）的点：用画笔拖动涂选，Shift+拖动擦除，Ctrl+拖动框选矩形内的点。每个孔洞都由其对称部位填补。</translation>
    </message>
    <message>
        <source>New Hole</source>
        <translation>新建孔洞</translation>
    </message>
    <message>
        <source>The next stroke paints another hole</source>
        <translation>下一笔涂选另一个孔洞</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <source>Unpaint the selected hole</source>
        <translation>清除所选孔洞的涂选</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <source>Remove the selected hole from the list</source>
        <translation>从列表中移除所选孔洞</translation>
    </message>
    <message>
        <source>Completion</source>
        <translation>补全</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>预览</translation>
    </message>
    <message>
        <source>Fill the holes from their symmetric counterparts (§4.6) and show the new points</source>
        <translation>用对称部位填补孔洞（§4.6）并显示新点</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop the preview being computed</source>
        <translation>停止正在计算的预览</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>接受</translation>
    </message>
    <message>
        <source>Add the new points to the cloud (undoable); the scanned points stay as they are</source>
        <translation>将新点加入点云（可撤销）；扫描得到的点保持不变</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>放弃</translation>
    </message>
    <message>
        <source>Drop the preview</source>
        <translation>丢弃预览</translation>
    </message>
    <message>
        <source>Open a cloud and its skeleton first.</source>
        <translation>请先打开点云及其骨架。</translation>
    </message>
    <message>
        <source>The completion needs the detection&apos;s symmetric node pairs of this cloud: run the detection first.</source>
        <translation>补全需要此点云检测得到的对称节点对：请先运行检测。</translation>
    </message>
    <message>
        <source>The detection found no symmetric node pairs: nothing to complete the holes from.</source>
        <translation>检测未找到对称节点对：无法据此填补孔洞。</translation>
    </message>
    <message>
        <source>Paint a hole first (Paint, then drag over the points around the hole).</source>
        <translation>请先涂选孔洞（点击“涂选孔洞”，然后在孔洞周围的点上拖动）。</translation>
    </message>
    <message>
        <source>Waiting for the detection to finish; the preview follows.</source>
        <translation>正在等待检测完成，随后进行预览。</translation>
    </message>
    <message numerus="yes">
        <source>Filling %n hole(s)…</source>
        <translation>
            <numerusform>正在填补 %n 个孔洞…</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Cancelled; no points were added</source>
        <translation>已取消；未添加任何点</translation>
    </message>
    <message>
        <source>The completion failed: %1</source>
        <translation>补全失败：%1</translation>
    </message>
    <message>
        <source>The completion found nothing to add (see the notes below).</source>
        <translation>补全未找到可添加的点（见下方说明）。</translation>
    </message>
    <message numerus="yes">
        <source>Completion preview: %n new point(s)</source>
        <translation>
            <numerusform>补全预览：%n 个新点</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing to accept: preview first.</source>
        <translation>没有可接受的内容：请先预览。</translation>
    </message>
    <message numerus="yes">
        <source>The cloud holds %n synthesized point(s) now (Edit ▸ Undo takes them out again).</source>
        <translation>
            <numerusform>点云现含 %n 个合成点（编辑 ▸ 撤销可将其移除）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Preview discarded</source>
        <translation>已丢弃预览</translation>
    </message>
    <message>
        <source>No skeleton node lies in or near this hole: paint closer to the skeleton, or a larger region.</source>
        <translation>此孔洞内或附近没有骨架节点：请在更靠近骨架处涂选，或涂选更大的区域。</translation>
    </message>
    <message>
        <source>Some skeleton nodes near the hole have no symmetric partner with enough points: that part stays open.</source>
        <translation>孔洞附近的部分骨架节点没有点数足够的对称节点：该部分仍保持缺失。</translation>
    </message>
    <message>
        <source>The symmetric pairs did not fix the mirror plane; a default orientation was used: check the new points.</source>
        <translation>对称节点对未能确定镜像平面，已使用默认方向：请检查新点。</translation>
    </message>
    <message>
        <source>Too little surface around the hole overlaps the copied points: the alignment (ICP) was skipped.</source>
        <translation>孔洞周围与复制点重叠的表面过少：已跳过对齐（ICP）。</translation>
    </message>
    <message>
        <source>The alignment (ICP) did not improve the fit; the skeleton&apos;s transport was kept.</source>
        <translation>对齐（ICP）未能改善拟合，保留了沿骨架的传输结果。</translation>
    </message>
    <message>
        <source>Every copied point lies on existing surface: nothing seems to be missing here.</source>
        <translation>所有复制点都落在已有表面上：此处似乎没有缺失。</translation>
    </message>
    <message>
        <source>Hole %1 · sphere at (%2, %3, %4), radius %5</source>
        <translation>孔洞 %1 · 球心 (%2, %3, %4)，半径 %5</translation>
    </message>
    <message numerus="yes">
        <source>Hole %1 · %n painted point(s)</source>
        <translation>
            <numerusform>孔洞 %1 · 已涂选 %n 个点</numerusform>
        </translation>
    </message>
    <message>
        <source>Paint a hole: Paint, then drag over the points around it.</source>
        <translation>涂选孔洞：点击“涂选孔洞”，然后在其周围的点上拖动。</translation>
    </message>
    <message>
        <source>Preview fills the holes from their symmetric counterparts.</source>
        <translation>“预览”会用对称部位填补孔洞。</translation>
    </message>
    <message>
        <source>Hole %1</source>
        <translation>孔洞 %1</translation>
    </message>
    <message numerus="yes">
        <source>%n point(s) added</source>
        <translation>
            <numerusform>添加了 %n 个点</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n node pair(s) used</source>
        <translation>
            <numerusform>使用了 %n 个节点对</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>ICP residual %1 → %2 (%3 × the point spacing), %n iteration(s)</source>
        <translation>
            <numerusform>ICP 残差 %1 → %2（点间距的 %3 倍），迭代 %n 次</numerusform>
        </translation>
    </message>
    <message>
        <source>Residual %1 (no ICP)</source>
        <translation>残差 %1（未进行 ICP）</translation>
    </message>
    <message numerus="yes">
        <source>A painted hole of the session names points the cloud does not have (it has %n point(s)): the hole is left out</source>
        <translation>
            <numerusform>会话中的一个涂选孔洞引用了点云中不存在的点（点云有 %n 个点）：该孔洞被忽略</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Preview: %n new point(s) in orange. Accept adds them to the cloud.</source>
        <translation>
            <numerusform>预览：%n 个新点（橙色）。点击“接受”将其加入点云。</numerusform>
        </translation>
    </message>
    <message>
        <source>Find Holes</source>
        <translation>查找孔洞</translation>
    </message>
    <message>
        <source>Find the holes from the symmetry: the parts whose mirror image is missing (remove those you do not want)</source>
        <translation>根据对称性查找孔洞：镜像缺失的部分（移除不需要的孔洞）</translation>
    </message>
    <message>
        <source>Finding holes needs the detection&apos;s point map: run it first.</source>
        <translation>查找孔洞需要检测的点映射：请先运行检测。</translation>
    </message>
    <message>
        <source>No hole found: every part&apos;s mirror image is present.</source>
        <translation>未找到孔洞：每个部分的镜像都存在。</translation>
    </message>
    <message numerus="yes">
        <source>Found %n hole(s), largest first (%1 points without their mirror image); remove those you do not want, then Preview.</source>
        <translation>
            <numerusform>找到 %n 个孔洞，按大小排列（各有 %1 个点缺少镜像）；移除不需要的孔洞，然后点击“预览”。</numerusform>
        </translation>
    </message>
    <message>
        <source>The copied surface does not fit the rim of the hole (its residual is above completion.max_residual): nothing was added. A better skeleton may place it.</source>
        <translation>复制的表面与孔洞边缘不吻合（残差超过 completion.max_residual）：未添加任何点。更好的骨架或许能放准它。</translation>
    </message>
</context>
<context>
    <name>symskel::gui::DataPanel</name>
    <message>
        <source>Cloud…</source>
        <translation>点云…</translation>
    </message>
    <message>
        <source>Open a point cloud or mesh (PLY, XYZ, PTS, TXT, CSV, PCD, OFF, OBJ, STL)</source>
        <translation>打开点云或网格（PLY、XYZ、PTS、TXT、CSV、PCD、OFF、OBJ、STL）</translation>
    </message>
    <message>
        <source>Skeleton…</source>
        <translation>骨架…</translation>
    </message>
    <message>
        <source>Open a curve skeleton (CG, OBJ polylines, PLY edges, CGAL polylines, SWC, TGF, .skeleton)</source>
        <translation>打开曲线骨架（CG、OBJ 折线、PLY 边、CGAL 折线、SWC、TGF、.skeleton）</translation>
    </message>
    <message>
        <source>Surface map…</source>
        <translation>表面映射…</translation>
    </message>
    <message>
        <source>Open a point → skeleton node map (one node index per point)</source>
        <translation>打开 点 → 骨架节点 映射（每个点一个节点索引）</translation>
    </message>
    <message>
        <source>Bundled samples…</source>
        <translation>内置示例…</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>加载中…</translation>
    </message>
    <message>
        <source>Point cloud</source>
        <translation>点云</translation>
    </message>
    <message>
        <source>Skeleton</source>
        <translation>骨架</translation>
    </message>
    <message>
        <source>Preprocessing (§3.1)</source>
        <translation>预处理（§3.1）</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>采样数</translation>
    </message>
    <message>
        <source>Node spacing</source>
        <translation>节点间距</translation>
    </message>
    <message>
        <source>normals</source>
        <translation>法向</translation>
    </message>
    <message>
        <source>colours</source>
        <translation>颜色</translation>
    </message>
    <message>
        <source>sampled from a mesh</source>
        <translation>由网格采样</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 points%3&lt;br&gt;box %4 × %5 × %6, diagonal %7</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 个点%3&lt;br&gt;包围盒 %4 × %5 × %6，对角线 %7</translation>
    </message>
    <message>
        <source>&lt;i&gt;No cloud: open one, drop a file here, or pick a bundled sample.&lt;/i&gt;</source>
        <translation>&lt;i&gt;无点云：请打开文件、将文件拖放到此处，或选择内置示例。&lt;/i&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 nodes, %3 edges</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 个节点，%3 条边</translation>
    </message>
    <message>
        <source>&lt;br&gt;surface map: %1</source>
        <translation>&lt;br&gt;表面映射：%1</translation>
    </message>
    <message>
        <source>&lt;br&gt;surface map: nearest node</source>
        <translation>&lt;br&gt;表面映射：最近节点</translation>
    </message>
    <message>
        <source>&lt;i&gt;No skeleton.&lt;/i&gt;</source>
        <translation>&lt;i&gt;无骨架。&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Refined: %1 nodes, h = %2&lt;br&gt;%3 terminals, %4 junctions, %5 branches</source>
        <translation>细化后：%1 个节点，h = %2&lt;br&gt;%3 个端点，%4 个分支节点，%5 条分支</translation>
    </message>
    <message>
        <source>&lt;br&gt;%1 input nodes closer than h dropped (over-dense skeleton)</source>
        <translation>&lt;br&gt;已删除 %1 个间距小于 h 的输入节点（骨架过密）</translation>
    </message>
    <message>
        <source>Skeleton extraction (Cao et al. 2010)</source>
        <translation>骨架提取（Cao 等，2010）</translation>
    </message>
    <message>
        <source>Neighbours k</source>
        <translation>近邻数 k</translation>
    </message>
    <message>
        <source>Ball radius</source>
        <translation>球半径</translation>
    </message>
    <message>
        <source>Extract skeleton</source>
        <translation>提取骨架</translation>
    </message>
    <message>
        <source>Extract a curve skeleton and its point → node map from the cloud (Laplacian-based contraction); it replaces the current skeleton (undoable)</source>
        <translation>从点云提取曲线骨架及其 点 → 节点 映射（基于拉普拉斯的收缩）；将替换当前骨架（可撤销）</translation>
    </message>
    <message>
        <source>Save skeleton…</source>
        <translation>保存骨架…</translation>
    </message>
    <message>
        <source>Write the skeleton as .cg or .ply, and its point → node map next to it</source>
        <translation>将骨架写为 .cg 或 .ply，并在同一目录写入其 点 → 节点 映射</translation>
    </message>
    <message>
        <source>extracted from the cloud (not saved)</source>
        <translation>从点云提取（未保存）</translation>
    </message>
    <message>
        <source>&lt;br&gt;surface map: the extraction&apos;s</source>
        <translation>&lt;br&gt;表面映射：提取所得</translation>
    </message>
    <message>
        <source>Twig reach</source>
        <translation>细枝伸展</translation>
    </message>
    <message>
        <source>Prune shorter than</source>
        <translation>剪除短于</translation>
    </message>
</context>
<context>
    <name>symskel::gui::Document</name>
    <message>
        <source>Open cloud %1</source>
        <translation>打开点云 %1</translation>
    </message>
    <message>
        <source>Open skeleton %1</source>
        <translation>打开骨架 %1</translation>
    </message>
    <message>
        <source>Open surface map %1</source>
        <translation>打开表面映射 %1</translation>
    </message>
    <message>
        <source>Open %1 and %2</source>
        <translation>打开 %1 和 %2</translation>
    </message>
    <message>
        <source>%1: open a cloud and its skeleton before their surface map</source>
        <translation>%1：请先打开点云及其骨架，再打开表面映射</translation>
    </message>
    <message>
        <source>Loading: %1</source>
        <translation>正在加载：%1</translation>
    </message>
    <message>
        <source>Elephant (mesh vertices, 25-joint skeleton)</source>
        <translation>大象（网格顶点，25 关节骨架）</translation>
    </message>
    <message>
        <source>Test animation (low-poly humanoid)</source>
        <translation>测试动画（低多边形人形）</translation>
    </message>
    <message>
        <source>Set %1 = %2</source>
        <translation>设置 %1 = %2</translation>
    </message>
    <message>
        <source>Cancelled; the previous result is kept</source>
        <translation>已取消，保留上一次的结果</translation>
    </message>
    <message>
        <source>Detection finished: %1 symmetric node pairs, %2 clusters, %3 regions; %4 of %5 stages recomputed in %6 ms</source>
        <translation>检测完成：%1 个对称节点对，%2 个聚类，%3 个区域；重新计算了 %5 个阶段中的 %4 个，用时 %6 ms</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Session saved: %1</source>
        <translation>会话已保存：%1</translation>
    </message>
    <message>
        <source>Open session %1</source>
        <translation>打开会话 %1</translation>
    </message>
    <message>
        <source>%1 does not fit %2: its position or size differs from the cloud&apos;s (another shape, or other units?); the detection runs, but its result means nothing</source>
        <translation>%1 与 %2 不匹配：其位置或尺寸与点云不同（是另一个形状，或单位不同？）；检测仍会运行，但结果没有意义</translation>
    </message>
    <message>
        <source>Skeleton extraction cancelled</source>
        <translation>骨架提取已取消</translation>
    </message>
    <message>
        <source>skeleton extracted from %1</source>
        <translation>从 %1 提取的骨架</translation>
    </message>
    <message>
        <source>Extracted a skeleton of %1 nodes in %2 contraction iterations</source>
        <translation>已提取骨架：%1 个节点，收缩迭代 %2 次</translation>
    </message>
    <message>
        <source>Extract skeleton</source>
        <translation>提取骨架</translation>
    </message>
    <message>
        <source>Delete skeleton node %1</source>
        <translation>删除骨架节点 %1</translation>
    </message>
    <message>
        <source>Delete skeleton edge %1–%2</source>
        <translation>删除骨架边 %1–%2</translation>
    </message>
    <message>
        <source>Add skeleton edge %1–%2</source>
        <translation>添加骨架边 %1–%2</translation>
    </message>
    <message>
        <source>Merge skeleton nodes %1 and %2</source>
        <translation>合并骨架节点 %1 和 %2</translation>
    </message>
    <message>
        <source>Move skeleton node %1</source>
        <translation>移动骨架节点 %1</translation>
    </message>
    <message>
        <source>The session&apos;s skeleton map does not fit the cloud; nearest nodes are used</source>
        <translation>会话中的骨架映射与点云不匹配；改用最近节点</translation>
    </message>
    <message>
        <source>Edited skeleton of the session</source>
        <translation>会话中编辑过的骨架</translation>
    </message>
    <message>
        <source>Load ground truth %1</source>
        <translation>加载真值 %1</translation>
    </message>
    <message>
        <source>Clear the ground truth</source>
        <translation>清除真值</translation>
    </message>
    <message>
        <source>%1: open a cloud before its ground truth</source>
        <translation>%1：请先打开点云，再加载其真值</translation>
    </message>
    <message>
        <source>%1: another cloud was opened while it was read; load it again</source>
        <translation>%1：读取期间打开了另一个点云；请重新加载</translation>
    </message>
    <message>
        <source>Ground truth %1: %2 pairs</source>
        <translation>真值 %1：%2 对</translation>
    </message>
    <message>
        <source>The mesh-geodesic error needs the faces of a mesh; the cloud has none</source>
        <translation>网格测地误差需要网格的面；该点云没有面</translation>
    </message>
    <message>
        <source>The ground truth names the scanned points only: it is set aside with the completed cloud (Undo brings it back)</source>
        <translation>真值只对应扫描得到的点：补全后的点云暂不使用真值（撤销可恢复）</translation>
    </message>
    <message numerus="yes">
        <source>Complete %n hole(s)</source>
        <translation>
            <numerusform>补全 %n 个孔洞</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> (+%n point(s))</source>
        <translation>
            <numerusform>（+%n 个点）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Completion accepted: %n point(s) added</source>
        <translation>
            <numerusform>已接受补全：添加了 %n 个点</numerusform>
        </translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>No two candidate skeletons give agreeing detections (best %1): the extracted skeleton is likely wrong; open a skeleton file instead</source>
        <translation>没有两个候选骨架给出一致的检测结果（最佳 %1）：提取的骨架很可能有误；请改为打开骨架文件</translation>
    </message>
    <message>
        <source>confidence</source>
        <translation>置信度</translation>
    </message>
    <message>
        <source>agreement</source>
        <translation>一致度</translation>
    </message>
    <message>
        <source>the level-set skeleton</source>
        <translation>水平集骨架</translation>
    </message>
    <message>
        <source>Extracting a skeleton from %1 (candidates: Laplacian-based contraction, Cao et al. 2010, and level sets of the average geodesic distance)</source>
        <translation>正在从 %1 提取骨架（候选：拉普拉斯收缩，Cao 等 2010，以及平均测地距离的水平集）</translation>
    </message>
    <message>
        <source>Extracting a skeleton from %1 (Laplacian-based contraction, Cao et al. 2010)</source>
        <translation>正在从 %1 提取骨架（拉普拉斯收缩，Cao 等 2010）</translation>
    </message>
    <message>
        <source>Extracted %1 candidate skeletons; %2 of their detections %3; kept %4</source>
        <translation>提取了 %1 个候选骨架；其检测的%2为 %3；保留 %4</translation>
    </message>
    <message>
        <source>contraction seed %1</source>
        <translation>收缩种子 %1</translation>
    </message>
    <message>
        <source>the mean curvature skeleton</source>
        <translation>平均曲率骨架</translation>
    </message>
    <message>
        <source>Closed the skeleton %1: it belongs to %2 (Edit ▸ Undo brings it back)</source>
        <translation>已关闭骨架 %1：它属于 %2（编辑 ▸ 撤销可恢复）</translation>
    </message>
    <message>
        <source>(extracted)</source>
        <translation>（提取的）</translation>
    </message>
    <message>
        <source>%1 has no skeleton: extracting one first (Run ▸ Extract skeleton), then detecting</source>
        <translation>%1 没有骨架：先提取一个（运行 ▸ 提取骨架），然后检测</translation>
    </message>
    <message>
        <source>Nothing to detect: open a point cloud first (File ▸ Open cloud…, Ctrl+O)</source>
        <translation>没有可检测的内容：请先打开点云（文件 ▸ 打开点云…，Ctrl+O）</translation>
    </message>
    <message>
        <source>The extracted skeleton was dropped: another cloud was opened while it was made</source>
        <translation>提取的骨架已丢弃：提取期间打开了另一个点云</translation>
    </message>
    <message>
        <source>Skeleton extraction superseded</source>
        <translation>骨架提取已被取代</translation>
    </message>
    <message numerus="yes">
        <source>The completed scan (%n synthesized point(s)) is saved with the session: %1</source>
        <translation>
            <numerusform>补全后的扫描（%n 个合成点）已随会话保存：%1</numerusform>
        </translation>
    </message>
    <message>
        <source>Closed the skeleton %1: it does not fit %2 (Edit ▸ Undo brings it back)</source>
        <translation>已关闭骨架 %1：它与 %2 不匹配（编辑 ▸ 撤销可恢复）</translation>
    </message>
    <message>
        <source>%1 does not fit %2: its position or size differs from the cloud&apos;s (another shape, or other units?); the skeleton was not loaded</source>
        <translation>%1 与 %2 不匹配：其位置或尺寸与点云不同（是另一个形状，或单位不同？）；未加载该骨架</translation>
    </message>
</context>
<context>
    <name>symskel::gui::EvaluationPanel</name>
    <message>
        <source>Load Ground Truth…</source>
        <translation>加载真值…</translation>
    </message>
    <message>
        <source>A ground-truth symmetric map of the cloud: X.vts with X.sym.vts next to it (TOSCA/BCICP, 1-based vertex pairs), or a list of each point&apos;s 0-based partner (-1 for none)</source>
        <translation>点云的真值对称映射：X.vts 及其旁边的 X.sym.vts（TOSCA/BCICP，从 1 开始编号的顶点对），或每个点的对称点列表（从 0 开始编号，-1 表示无）</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <source>Forget the ground truth (undoable)</source>
        <translation>清除真值（可撤销）</translation>
    </message>
    <message>
        <source>Euclidean</source>
        <translation>欧氏距离</translation>
    </message>
    <message>
        <source>Mesh geodesic</source>
        <translation>网格测地距离</translation>
    </message>
    <message>
        <source>How the error between the detected and the true partner is measured: straight line, or shortest path along the mesh edges (meshes only; slower)</source>
        <translation>检测到的对称点与真实对称点之间误差的度量方式：直线距离，或沿网格边的最短路径（仅限网格；较慢）</translation>
    </message>
    <message>
        <source>Error distance</source>
        <translation>误差距离</translation>
    </message>
    <message>
        <source>The error (÷ bounding-box diagonal) at which the 3D view&apos;s error colouring saturates</source>
        <translation>三维视图误差着色达到饱和时的误差（÷ 包围盒对角线）</translation>
    </message>
    <message>
        <source>Colour by Error</source>
        <translation>按误差着色</translation>
    </message>
    <message>
        <source>Colour the cloud by each sample&apos;s error in the 3D view</source>
        <translation>在三维视图中按每个样本的误差为点云着色</translation>
    </message>
    <message>
        <source>Colour limit ε</source>
        <translation>着色上限 ε</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>Rate at 5%</source>
        <translation>5% 处对应率</translation>
    </message>
    <message>
        <source>Rate at 10%</source>
        <translation>10% 处对应率</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>覆盖率</translation>
    </message>
    <message>
        <source>Orbit consistency</source>
        <translation>轨道一致性</translation>
    </message>
    <message>
        <source>Region consistency</source>
        <translation>区域一致性</translation>
    </message>
    <message>
        <source>Evaluated</source>
        <translation>已评估</translation>
    </message>
    <message>
        <source>Share of the evaluated samples whose detected partner lies within 5% of the bounding-box diagonal (and of √area, for meshes) of the true one (Kim et al. 2010)</source>
        <translation>检测到的对称点与真实对称点的距离在包围盒对角线（网格还有 √面积）5% 以内的已评估样本比例（Kim 等，2010）</translation>
    </message>
    <message>
        <source>The same within 10%</source>
        <translation>同上，阈值为 10%</translation>
    </message>
    <message>
        <source>Share of the evaluated samples with a detected partner</source>
        <translation>有检测到的对称点的已评估样本比例</translation>
    </message>
    <message>
        <source>Share of the evaluated samples whose true partner lies in the sample&apos;s orbit (cluster)</source>
        <translation>真实对称点位于该样本所在轨道（聚类）中的已评估样本比例</translation>
    </message>
    <message>
        <source>Share whose true partner lies in the expected region: the same one for a self-symmetric region, the partner region for a pair</source>
        <translation>真实对称点位于预期区域中的比例：自对称区域为其本身，成对区域为其配对区域</translation>
    </message>
    <message>
        <source>Samples with a true partner: the denominator of every share</source>
        <translation>有真实对称点的样本数：各比例的分母</translation>
    </message>
    <message>
        <source>%1: %2 pairs, %3 of %4 points with a true partner</source>
        <translation>%1：%2 对，%4 个点中 %3 个有真实对称点</translation>
    </message>
    <message>
        <source>No mesh faces: no √area normalisation, Euclidean error only</source>
        <translation>没有网格面：无 √面积 归一化，仅欧氏误差</translation>
    </message>
    <message>
        <source>Mesh: %1 triangles</source>
        <translation>网格：%1 个三角形</translation>
    </message>
    <message>
        <source>No ground truth loaded.</source>
        <translation>未加载真值。</translation>
    </message>
    <message>
        <source>Open a cloud, then its ground truth.</source>
        <translation>请先打开点云，再加载其真值。</translation>
    </message>
    <message>
        <source>Load a ground truth (File ▸ Load Ground Truth…): X.vts with X.sym.vts, or a partner list.</source>
        <translation>请加载真值（文件 ▸ 加载真值…）：X.vts 及 X.sym.vts，或对称点列表。</translation>
    </message>
    <message>
        <source>Scoring…</source>
        <translation>正在评分…</translation>
    </message>
    <message>
        <source>Run the detection to score it against the truth.</source>
        <translation>运行检测后即可对照真值评分。</translation>
    </message>
    <message>
        <source>Scores of the previous result; the detection is running.</source>
        <translation>这是上一个结果的评分；检测正在运行。</translation>
    </message>
    <message>
        <source>Error along the mesh edges.</source>
        <translation>误差沿网格边度量。</translation>
    </message>
    <message>
        <source>Euclidean error.</source>
        <translation>欧氏误差。</translation>
    </message>
    <message>
        <source>%1 (diagonal) · %2 (√area)</source>
        <translation>%1（对角线）· %2（√面积）</translation>
    </message>
    <message>
        <source>%1 (%2 of %3)</source>
        <translation>%1（%3 个中的 %2 个）</translation>
    </message>
    <message>
        <source>— (no regions)</source>
        <translation>—（无区域）</translation>
    </message>
    <message>
        <source>%1 of %2 samples; %3 in no region</source>
        <translation>%2 个样本中的 %1 个；%3 个不属于任何区域</translation>
    </message>
    <message>
        <source>%1 of %2 samples</source>
        <translation>%2 个样本中的 %1 个</translation>
    </message>
</context>
<context>
    <name>symskel::gui::FiltersPanel</name>
    <message>
        <source>Preset:</source>
        <translation>预设：</translation>
    </message>
    <message>
        <source>SymSkel defaults</source>
        <translation>SymSkel 默认值</translation>
    </message>
    <message>
        <source>Paper (as printed)</source>
        <translation>论文（原文）</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>自定义</translation>
    </message>
    <message>
        <source>&lt;b&gt;default&lt;/b&gt;: SymSkel&apos;s measured defaults.&lt;br&gt;&lt;b&gt;paper&lt;/b&gt;: the method exactly as printed (support over all pairs, signed Eq. 2, vote threshold 0.1, no axis nodes, …).</source>
        <translation>&lt;b&gt;default&lt;/b&gt;：SymSkel 经实测确定的默认值。&lt;br&gt;&lt;b&gt;paper&lt;/b&gt;：与论文原文完全一致的方法（在所有节点对上统计支撑、带符号的式 2、投票阈值 0.1、不检测轴节点……）。</translation>
    </message>
    <message>
        <source>Similarity  (§3.3.1)</source>
        <translation>相似性（§3.3.1）</translation>
    </message>
    <message>
        <source>SDF threshold</source>
        <translation>SDF 阈值</translation>
    </message>
    <message>
        <source>Branch  (§3.3.2)</source>
        <translation>分支（§3.3.2）</translation>
    </message>
    <message>
        <source>Distance profile  (§3.3.3)</source>
        <translation>距离分布（§3.3.3）</translation>
    </message>
    <message>
        <source>Profile threshold</source>
        <translation>距离分布阈值</translation>
    </message>
    <message>
        <source>Symmetry support  (§3.3.4)</source>
        <translation>对称支撑（§3.3.4）</translation>
    </message>
    <message>
        <source>Fraction p_d</source>
        <translation>比例 p_d</translation>
    </message>
    <message>
        <source>Tolerance ε</source>
        <translation>容差 ε</translation>
    </message>
    <message>
        <source>Counted among</source>
        <translation>统计范围</translation>
    </message>
    <message>
        <source>Deviation (Eq. 2)</source>
        <translation>偏差（式 2）</translation>
    </message>
    <message>
        <source>Voting  (§3.4)</source>
        <translation>投票（§3.4）</translation>
    </message>
    <message>
        <source>Vote threshold</source>
        <translation>投票阈值</translation>
    </message>
    <message>
        <source>Row ratio</source>
        <translation>行比值</translation>
    </message>
    <message>
        <source>Consistency share</source>
        <translation>一致性比例</translation>
    </message>
    <message>
        <source>Consistency ε</source>
        <translation>一致性 ε</translation>
    </message>
    <message>
        <source>Axis nodes</source>
        <translation>轴节点</translation>
    </message>
    <message>
        <source>Axis tolerance</source>
        <translation>轴容差</translation>
    </message>
    <message>
        <source>Axis share</source>
        <translation>轴比例</translation>
    </message>
    <message>
        <source>Preset “%1”</source>
        <translation>预设“%1”</translation>
    </message>
    <message>
        <source>Electors</source>
        <translation>选举者</translation>
    </message>
    <message>
        <source>Elector pairs</source>
        <translation>选举者节点对</translation>
    </message>
    <message>
        <source>Symmetric</source>
        <translation>对称</translation>
    </message>
    <message>
        <source>Survivors</source>
        <translation>保留</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>显示</translation>
    </message>
    <message>
        <source>Draw these node pairs in the 3D view</source>
        <translation>在三维视图中绘制这些节点对</translation>
    </message>
    <message>
        <source>%1 nodes · %2 candidate pairs</source>
        <translation>%1 个节点 · %2 个候选节点对</translation>
    </message>
    <message>
        <source>C(N, 2) unordered pairs of the %1 refined skeleton nodes (%2 terminals, %3 junctions, %4 branches)</source>
        <translation>%1 个细化骨架节点构成的 C(N, 2) 个无序节点对（%2 个端点，%3 个分支节点，%4 条分支）</translation>
    </message>
    <message>
        <source>Not run yet</source>
        <translation>尚未运行</translation>
    </message>
    <message>
        <source>No skeleton loaded</source>
        <translation>未加载骨架</translation>
    </message>
    <message>
        <source>%1 distinct pairs</source>
        <translation>%1 个不同的节点对</translation>
    </message>
    <message>
        <source>|Π_e|: distinct node pairs over the %1 electors (seed and supporting pairs)</source>
        <translation>|Π_e|：%1 个选举者中互不相同的节点对（种子节点对和支撑节点对）</translation>
    </message>
    <message>
        <source>%1 of %2 nodes</source>
        <translation>%2 个节点中的 %1 个</translation>
    </message>
    <message>
        <source>Nodes equidistant from both nodes of the symmetric pairs (self-symmetric {n, n})</source>
        <translation>到对称节点对两端节点等距的节点（自对称 {n, n}）</translation>
    </message>
    <message>
        <source>electors</source>
        <translation>个选举者</translation>
    </message>
    <message>
        <source>pairs</source>
        <translation>对</translation>
    </message>
    <message>
        <source>%1 → %2 %3 (%4%)</source>
        <translation>%1 → %2 %3（%4%）</translation>
    </message>
    <message>
        <source>%1% of all %2 candidate pairs</source>
        <translation>占全部 %2 个候选节点对的 %1%</translation>
    </message>
    <message numerus="yes">
        <source>Last run: filters and Eq. 2 %1 ms · voting %2 ms · %n stage(s) recomputed%3</source>
        <translation>
            <numerusform>上次运行：过滤与式 2 %1 ms · 投票 %2 ms · 重新计算了 %n 个阶段%3</numerusform>
        </translation>
    </message>
    <message>
        <source> · later stages pending</source>
        <translation> · 后续阶段待计算</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>计算中…</translation>
    </message>
    <message>
        <source>Up to date</source>
        <translation>已是最新</translation>
    </message>
    <message>
        <source>Partial result</source>
        <translation>部分结果</translation>
    </message>
    <message>
        <source>Computing… %1 %</source>
        <translation>计算中… %1 %</translation>
    </message>
</context>
<context>
    <name>symskel::gui::HeatmapWidget</name>
    <message>
        <source>Click: zoom to this branch; a label on the other axis then pairs it with that branch&apos;s %1 (Fit first if it is out of view)</source>
        <translation>单击：缩放到此分支；随后单击另一坐标轴上的标签，可将其与该分支的%1配对（若不在视野内，先点“适应窗口”）</translation>
    </message>
    <message>
        <source>rows</source>
        <translation>行</translation>
    </message>
    <message>
        <source>columns</source>
        <translation>列</translation>
    </message>
</context>
<context>
    <name>symskel::gui::LegendWidget</name>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>……以及另外 %n 项</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>symskel::gui::LogPanel</name>
    <message>
        <source>Progress</source>
        <translation>进度</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop the detection in flight; the previous result stays</source>
        <translation>停止正在进行的检测，保留上一次的结果</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>Stage timings</source>
        <translation>各阶段耗时</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>阶段</translation>
    </message>
    <message>
        <source>Time (ms)</source>
        <translation>时间 (ms)</translation>
    </message>
    <message>
        <source>Share</source>
        <translation>占比</translation>
    </message>
    <message>
        <source>Wall-clock time of the stage&apos;s last computation; a cached stage keeps the time it took then</source>
        <translation>该阶段最近一次计算的实际耗时；使用缓存的阶段保留其当时的耗时</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Copy the selected lines, or the whole log, to the clipboard</source>
        <translation>将选中的行或整个日志复制到剪贴板</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>正在启动…</translation>
    </message>
    <message>
        <source>Warning: </source>
        <translation>警告：</translation>
    </message>
    <message>
        <source>Error: </source>
        <translation>错误：</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>加载中…</translation>
    </message>
    <message>
        <source>Preprocessing (§3.1)</source>
        <translation>预处理（§3.1）</translation>
    </message>
    <message>
        <source>Electors (§3.3)</source>
        <translation>选举者（§3.3）</translation>
    </message>
    <message>
        <source>Voting (§3.4)</source>
        <translation>投票（§3.4）</translation>
    </message>
    <message>
        <source>SCM (§3.5)</source>
        <translation>SCM（§3.5）</translation>
    </message>
    <message>
        <source>Point map</source>
        <translation>点映射</translation>
    </message>
    <message>
        <source>Spectral (§3.6)</source>
        <translation>谱分析（§3.6）</translation>
    </message>
    <message>
        <source>Regions</source>
        <translation>区域</translation>
    </message>
    <message>
        <source>No run yet.</source>
        <translation>尚未运行。</translation>
    </message>
    <message>
        <source>Total %1 ms · recomputed %2 of %3 stages (%4 from the stage cache)</source>
        <translation>总计 %1 ms · 重新计算了 %3 个阶段中的 %2 个（%4 个来自阶段缓存）</translation>
    </message>
</context>
<context>
    <name>symskel::gui::MainWindow</name>
    <message>
        <source>Cannot open the file</source>
        <translation>无法打开文件</translation>
    </message>
    <message>
        <source>Open a cloud and its skeleton, drop files here, or pick a bundled sample (File ▸ Samples).</source>
        <translation>请打开点云及其骨架、将文件拖放到此处，或选择内置示例（文件 ▸ 示例）。</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <source>Filters</source>
        <translation>过滤器</translation>
    </message>
    <message>
        <source>Vote matrix</source>
        <translation>投票矩阵</translation>
    </message>
    <message>
        <source>Clusters</source>
        <translation>聚类</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Open a point cloud or mesh</source>
        <translation>打开点云或网格</translation>
    </message>
    <message>
        <source>Open a skeleton</source>
        <translation>打开骨架</translation>
    </message>
    <message>
        <source>Open a surface map</source>
        <translation>打开表面映射</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>Open &amp;cloud…</source>
        <translation>打开点云(&amp;C)…</translation>
    </message>
    <message>
        <source>Open mesh, &amp;sampled…</source>
        <translation>打开网格并采样(&amp;S)…</translation>
    </message>
    <message>
        <source>Open a mesh and sample its surface</source>
        <translation>打开网格并在其表面采样</translation>
    </message>
    <message>
        <source>Open s&amp;keleton…</source>
        <translation>打开骨架(&amp;K)…</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Open surface &amp;map…</source>
        <translation>打开表面映射(&amp;M)…</translation>
    </message>
    <message>
        <source>Sa&amp;mples</source>
        <translation>示例(&amp;M)</translation>
    </message>
    <message>
        <source>&amp;Recent files</source>
        <translation>最近的文件(&amp;R)</translation>
    </message>
    <message>
        <source>Open s&amp;ession…</source>
        <translation>打开会话(&amp;E)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Open a session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>保存会话(&amp;S)</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>保存会话</translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation>会话另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <source>Result &amp;JSON…</source>
        <translation>结果 JSON(&amp;J)…</translation>
    </message>
    <message>
        <source>&amp;Labelled cloud (PLY)…</source>
        <translation>带标签的点云 (PLY)(&amp;L)…</translation>
    </message>
    <message>
        <source>Symmetric node &amp;pairs (CSV)…</source>
        <translation>对称节点对 (CSV)(&amp;P)…</translation>
    </message>
    <message>
        <source>3D view &amp;screenshot (PNG)…</source>
        <translation>三维视图截图 (PNG)(&amp;S)…</translation>
    </message>
    <message>
        <source>Ctrl+P</source>
        <translation>Ctrl+P</translation>
    </message>
    <message>
        <source>&amp;Window screenshot (PNG)…</source>
        <translation>窗口截图 (PNG)(&amp;W)…</translation>
    </message>
    <message>
        <source>Save a screenshot of the window</source>
        <translation>保存窗口截图</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>%1: cannot write</source>
        <translation>%1：无法写入</translation>
    </message>
    <message>
        <source>&amp;Vote matrix (PNG/SVG)…</source>
        <translation>投票矩阵 (PNG/SVG)(&amp;V)…</translation>
    </message>
    <message>
        <source>Export the vote matrix</source>
        <translation>导出投票矩阵</translation>
    </message>
    <message>
        <source>PNG images (*.png);;SVG drawings (*.svg)</source>
        <translation>PNG 图像 (*.png);;SVG 矢量图 (*.svg)</translation>
    </message>
    <message>
        <source>SFE s&amp;catter (PNG/SVG)…</source>
        <translation>SFE 散点图 (PNG/SVG)(&amp;C)…</translation>
    </message>
    <message>
        <source>Export the SFE scatter</source>
        <translation>导出 SFE 散点图</translation>
    </message>
    <message>
        <source>&amp;Eigenvalue plot (PNG/SVG)…</source>
        <translation>特征值图 (PNG/SVG)(&amp;E)…</translation>
    </message>
    <message>
        <source>Export the eigenvalue plot</source>
        <translation>导出特征值图</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Clear selection</source>
        <translation>清除选择(&amp;C)</translation>
    </message>
    <message>
        <source>Parameter &amp;preset</source>
        <translation>参数预设(&amp;P)</translation>
    </message>
    <message>
        <source>SymSkel defaults (measured)</source>
        <translation>SymSkel 默认值（实测）</translation>
    </message>
    <message>
        <source>Preset: SymSkel defaults</source>
        <translation>预设：SymSkel 默认值</translation>
    </message>
    <message>
        <source>The paper as printed</source>
        <translation>论文原文</translation>
    </message>
    <message>
        <source>Preset: the paper as printed</source>
        <translation>预设：论文原文</translation>
    </message>
    <message>
        <source>&amp;Load parameters…</source>
        <translation>加载参数(&amp;L)…</translation>
    </message>
    <message>
        <source>&amp;Save parameters…</source>
        <translation>保存参数(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Layers</source>
        <translation>图层(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Colour points by</source>
        <translation>点着色方式(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>面板(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Detect symmetry</source>
        <translation>检测对称性(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <source>&amp;Automatic re-run</source>
        <translation>自动重新运行(&amp;A)</translation>
    </message>
    <message>
        <source>Re-run the detection after every change of inputs or parameters</source>
        <translation>每次输入或参数改变后重新运行检测</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About SymSkel Studio</source>
        <translation>关于 SymSkel Studio(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 &amp;Qt</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>View</source>
        <translation>视图</translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation>无法保存会话</translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>无法打开会话</translation>
    </message>
    <message>
        <source>Recover the last session?</source>
        <translation>恢复上一次的会话？</translation>
    </message>
    <message>
        <source>SymSkel Studio did not close normally last time. Restore the session it autosaved (inputs, parameters and view)?</source>
        <translation>SymSkel Studio 上次未正常关闭。是否恢复自动保存的会话（输入、参数和视图）？</translation>
    </message>
    <message>
        <source>Recovered the autosaved session %1</source>
        <translation>已恢复自动保存的会话 %1</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <source>Unsaved session</source>
        <translation>会话未保存</translation>
    </message>
    <message>
        <source>The session has unsaved changes. Save it before closing?</source>
        <translation>会话有未保存的更改。是否在关闭前保存？</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1%2 — SymSkel Studio</source>
        <translation>%1%2 — SymSkel Studio</translation>
    </message>
    <message>
        <source>Nothing to export</source>
        <translation>没有可导出的内容</translation>
    </message>
    <message>
        <source>Run the detection first.</source>
        <translation>请先运行检测。</translation>
    </message>
    <message>
        <source>Export the result</source>
        <translation>导出结果</translation>
    </message>
    <message>
        <source>SymSkel results (*.json)</source>
        <translation>SymSkel 结果 (*.json)</translation>
    </message>
    <message>
        <source>Result written: %1</source>
        <translation>结果已写入：%1</translation>
    </message>
    <message>
        <source>Export the labelled cloud</source>
        <translation>导出带标签的点云</translation>
    </message>
    <message>
        <source>PLY clouds (*.ply)</source>
        <translation>PLY 点云 (*.ply)</translation>
    </message>
    <message>
        <source>Labelled cloud written: %1</source>
        <translation>带标签的点云已写入：%1</translation>
    </message>
    <message>
        <source>Export the symmetric node pairs</source>
        <translation>导出对称节点对</translation>
    </message>
    <message>
        <source>CSV tables (*.csv)</source>
        <translation>CSV 表格 (*.csv)</translation>
    </message>
    <message>
        <source>Node pairs written: %1</source>
        <translation>节点对已写入：%1</translation>
    </message>
    <message>
        <source>Save a screenshot of the 3D view</source>
        <translation>保存三维视图截图</translation>
    </message>
    <message>
        <source>Load parameters</source>
        <translation>加载参数</translation>
    </message>
    <message>
        <source>Parameter files (*.json)</source>
        <translation>参数文件 (*.json)</translation>
    </message>
    <message>
        <source>Load parameters %1</source>
        <translation>加载参数 %1</translation>
    </message>
    <message>
        <source>Cannot load the parameters</source>
        <translation>无法加载参数</translation>
    </message>
    <message>
        <source>Save parameters</source>
        <translation>保存参数</translation>
    </message>
    <message>
        <source>Cannot save the parameters</source>
        <translation>无法保存参数</translation>
    </message>
    <message>
        <source>About SymSkel Studio</source>
        <translation>关于 SymSkel Studio</translation>
    </message>
    <message>
        <source>Open the point cloud of this skeleton (File ▸ Open cloud…, Ctrl+O).</source>
        <translation>打开该骨架对应的点云（文件 ▸ 打开点云…，Ctrl+O）。</translation>
    </message>
    <message>
        <source>Save the skeleton</source>
        <translation>保存骨架</translation>
    </message>
    <message>
        <source>Skeletons (*.cg *.ply)</source>
        <translation>骨架 (*.cg *.ply)</translation>
    </message>
    <message>
        <source>Skeleton written: %1</source>
        <translation>骨架已写入：%1</translation>
    </message>
    <message>
        <source>Cannot save the skeleton</source>
        <translation>无法保存骨架</translation>
    </message>
    <message>
        <source>E&amp;xtract skeleton</source>
        <translation>提取骨架(&amp;X)</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Select a node of the input skeleton first (click a joint in the 3D view)</source>
        <translation>请先选择输入骨架的一个节点（在三维视图中单击关节）</translation>
    </message>
    <message>
        <source>S&amp;keleton</source>
        <translation>骨架(&amp;K)</translation>
    </message>
    <message>
        <source>Cannot edit the skeleton</source>
        <translation>无法编辑骨架</translation>
    </message>
    <message>
        <source>&amp;Mark selected node</source>
        <translation>标记所选节点(&amp;M)</translation>
    </message>
    <message>
        <source>M</source>
        <translation>M</translation>
    </message>
    <message>
        <source>Marked skeleton node %1; now select another node</source>
        <translation>已标记骨架节点 %1；请再选择另一个节点</translation>
    </message>
    <message>
        <source>&amp;Delete selected node</source>
        <translation>删除所选节点(&amp;D)</translation>
    </message>
    <message>
        <source>Mark a node first (Skeleton ▸ Mark selected node), then select the other one</source>
        <translation>请先标记一个节点（骨架 ▸ 标记所选节点），再选择另一个节点</translation>
    </message>
    <message>
        <source>&amp;Add edge: marked – selected</source>
        <translation>添加边：标记节点 – 所选节点(&amp;A)</translation>
    </message>
    <message>
        <source>D&amp;elete edge: marked – selected</source>
        <translation>删除边：标记节点 – 所选节点(&amp;E)</translation>
    </message>
    <message>
        <source>Me&amp;rge selected into marked</source>
        <translation>将所选节点合并到标记节点(&amp;R)</translation>
    </message>
    <message>
        <source>Mo&amp;ve selected node…</source>
        <translation>移动所选节点(&amp;V)…</translation>
    </message>
    <message>
        <source>Move skeleton node %1</source>
        <translation>移动骨架节点 %1</translation>
    </message>
    <message>
        <source>New position x y z:</source>
        <translation>新位置 x y z：</translation>
    </message>
    <message>
        <source>%1: expected three numbers, x y z</source>
        <translation>%1：应为三个数 x y z</translation>
    </message>
    <message>
        <source>E&amp;xtract skeleton from the cloud</source>
        <translation>从点云提取骨架(&amp;X)</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>评估</translation>
    </message>
    <message>
        <source>Load &amp;Ground Truth…</source>
        <translation>加载真值(&amp;G)…</translation>
    </message>
    <message>
        <source>Score the detection against a ground-truth symmetric map of the cloud (X.vts + X.sym.vts, or a partner list)</source>
        <translation>对照点云的真值对称映射（X.vts + X.sym.vts，或对称点列表）为检测结果评分</translation>
    </message>
    <message>
        <source>&amp;Correspondence-rate curve (PNG/SVG)…</source>
        <translation>对应率曲线(&amp;C) (PNG/SVG)…</translation>
    </message>
    <message>
        <source>Load a ground truth and run the detection first.</source>
        <translation>请先加载真值并运行检测。</translation>
    </message>
    <message>
        <source>Export the correspondence-rate curve</source>
        <translation>导出对应率曲线</translation>
    </message>
    <message>
        <source>Cannot load a ground truth</source>
        <translation>无法加载真值</translation>
    </message>
    <message>
        <source>Open the cloud first: a ground truth names its points.</source>
        <translation>请先打开点云：真值引用的是点云中的点。</translation>
    </message>
    <message>
        <source>Load a ground-truth symmetric map</source>
        <translation>加载真值对称映射</translation>
    </message>
    <message>
        <source>Completion</source>
        <translation>补全</translation>
    </message>
    <message>
        <source>Co&amp;mpleted scan (PLY/XYZ/PCD)…</source>
        <translation>补全后的扫描(&amp;M)（PLY/XYZ/PCD）…</translation>
    </message>
    <message>
        <source>Completed scan, &amp;new points only…</source>
        <translation>补全后的扫描，仅新点(&amp;N)…</translation>
    </message>
    <message>
        <source>Export only the points made by completion</source>
        <translation>仅导出补全生成的点</translation>
    </message>
    <message>
        <source>Open a cloud and complete it first (Completion panel).</source>
        <translation>请先打开点云并进行补全（“补全”面板）。</translation>
    </message>
    <message>
        <source>New points written: %1 (%2 points)</source>
        <translation>已写入新点：%1（%2 个点）</translation>
    </message>
    <message>
        <source>Completed scan written: %1 (%2 points, %3 synthesized)</source>
        <translation>已写入补全后的扫描：%1（%2 个点，其中 %3 个为合成点）</translation>
    </message>
    <message>
        <source>&lt;h3&gt;SymSkel Studio %1&lt;/h3&gt;&lt;p&gt;Git revision %2&lt;/p&gt;&lt;p&gt;Intrinsic symmetry of imperfect point clouds through their curve skeletons.&lt;/p&gt;&lt;p&gt;Implements %3.&lt;/p&gt;&lt;p&gt;Bundled sample shapes (File ▸ Samples), for research and academic use with attribution: the elephant from libigl-tutorial-data and alecjacobson/common-3d-test-models; the test animation humanoid from taiya/cloudcontr (Cao, Tagliasacchi, Olson, Zhang, Cohen-Or, &lt;i&gt;Point Cloud Skeletons via Laplacian-Based Contraction&lt;/i&gt;, SMI 2010). Cite these sources in any publication that uses the shapes.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;SymSkel Studio %1&lt;/h3&gt;&lt;p&gt;Git 修订版本 %2&lt;/p&gt;&lt;p&gt;借助曲线骨架检测不完美点云的内蕴对称性。&lt;/p&gt;&lt;p&gt;实现了论文 %3（基于骨架的点云内蕴对称检测）。&lt;/p&gt;&lt;p&gt;随附的示例形状（文件 ▸ 示例）仅供署名的科研与学术使用：大象来自 libigl-tutorial-data 与 alecjacobson/common-3d-test-models；测试动画人形来自 taiya/cloudcontr（Cao、Tagliasacchi、Olson、Zhang、Cohen-Or，&lt;i&gt;Point Cloud Skeletons via Laplacian-Based Contraction&lt;/i&gt;，SMI 2010）。在任何使用这些形状的出版物中请引用上述来源。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>No skeleton yet: ▶ Detect (F5) extracts one from the cloud (Run ▸ Extract skeleton), or open the cloud&apos;s skeleton (File ▸ Open skeleton…, Ctrl+K).</source>
        <translation>尚无骨架：▶ 检测（F5）会从点云提取一个（运行 ▸ 提取骨架），或打开点云的骨架（文件 ▸ 打开骨架…，Ctrl+K）。</translation>
    </message>
    <message>
        <source>The painted holes or the completion preview are not saved. Save the session before closing?</source>
        <translation>涂选的孔洞或补全预览尚未保存。关闭前保存会话吗？</translation>
    </message>
    <message numerus="yes">
        <source>The session has unsaved changes, among them %n point(s) added by completion. Save it (with the completed scan beside it) before closing?</source>
        <translation>
            <numerusform>会话有未保存的更改，其中包括补全添加的 %n 个点。关闭前保存会话（并在旁边保存补全后的扫描）吗？</numerusform>
        </translation>
    </message>
    <message>
        <source>XYZ text with a synthesized column (*.xyz)</source>
        <translation>带合成标记列的 XYZ 文本 (*.xyz)</translation>
    </message>
    <message>
        <source>PLY clouds, with a synthesized flag per point (*.ply)</source>
        <translation>PLY 点云，每点带合成标记 (*.ply)</translation>
    </message>
    <message>
        <source>XYZ text, plain x y z (*.xyz)</source>
        <translation>XYZ 文本，仅 x y z (*.xyz)</translation>
    </message>
    <message>
        <source>PCD clouds, with a synthesized field (*.pcd)</source>
        <translation>PCD 点云，带合成字段 (*.pcd)</translation>
    </message>
    <message>
        <source>Export the completed scan</source>
        <translation>导出补全后的扫描</translation>
    </message>
    <message>
        <source>3D view screenshot</source>
        <translation>三维视图截图</translation>
    </message>
    <message>
        <source>%1× (%2 × %3 pixels)</source>
        <translation>%1×（%2 × %3 像素）</translation>
    </message>
    <message>
        <source>Transparent background</source>
        <translation>透明背景</translation>
    </message>
    <message>
        <source>The shape on an empty background (PNG with alpha), for figures and slides</source>
        <translation>形状位于空白背景上（带 alpha 通道的 PNG），用于插图和幻灯片</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>尺寸</translation>
    </message>
    <message>
        <source>Skeleton not loaded</source>
        <translation>未加载骨架</translation>
    </message>
</context>
<context>
    <name>symskel::gui::ParameterEditor</name>
    <message>
        <source>Unit: %1</source>
        <translation>单位：%1</translation>
    </message>
    <message>
        <source>Paper: %1 · SymSkel default: %2</source>
        <translation>论文取值：%1 · SymSkel 默认值：%2</translation>
    </message>
    <message>
        <source>Range: [%1, %2]</source>
        <translation>范围：[%1, %2]</translation>
    </message>
    <message>
        <source>Choices: %1</source>
        <translation>可选值：%1</translation>
    </message>
    <message>
        <source>On the slider: &lt;span style=&apos;color:#ffb74d&apos;&gt;▲&lt;/span&gt; the paper&apos;s value, ▲ SymSkel&apos;s default</source>
        <translation>滑块上：&lt;span style=&apos;color:#ffb74d&apos;&gt;▲&lt;/span&gt; 论文的取值，▲ SymSkel 的默认值</translation>
    </message>
    <message>
        <source>confidence</source>
        <translation>置信度 (confidence)</translation>
    </message>
    <message>
        <source>agreement</source>
        <translation>一致性 (agreement)</translation>
    </message>
    <message>
        <source>survivors</source>
        <translation>幸存节点对 (survivors)</translation>
    </message>
    <message>
        <source>all</source>
        <translation>全部 (all)</translation>
    </message>
    <message>
        <source>absolute</source>
        <translation>绝对值 (absolute)</translation>
    </message>
    <message>
        <source>signed</source>
        <translation>带符号 (signed)</translation>
    </message>
    <message>
        <source>mapped</source>
        <translation>映射 (mapped)</translation>
    </message>
    <message>
        <source>knn</source>
        <translation>k 近邻 (knn)</translation>
    </message>
    <message>
        <source>symmetric</source>
        <translation>对称节点对 (symmetric)</translation>
    </message>
    <message>
        <source>electors</source>
        <translation>选举者 (electors)</translation>
    </message>
    <message>
        <source>normalised</source>
        <translation>归一化 (normalised)</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>论文 (paper)</translation>
    </message>
    <message>
        <source>reflective</source>
        <translation>反射 (reflective)</translation>
    </message>
    <message>
        <source>scm</source>
        <translation>SCM (scm)</translation>
    </message>
    <message>
        <source>self-tuning</source>
        <translation>自调节 (self-tuning)</translation>
    </message>
    <message>
        <source>eigengap</source>
        <translation>特征间隙 (eigengap)</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>手动 (manual)</translation>
    </message>
</context>
<context>
    <name>symskel::gui::ProgressIndicator</name>
    <message>
        <source>Farthest point sampling (§3.1)</source>
        <translation>最远点采样（§3.1）</translation>
    </message>
    <message>
        <source>Electors: filters and intrinsic deviation (§3.3)</source>
        <translation>选举者：过滤与内蕴偏差（§3.3）</translation>
    </message>
    <message>
        <source>Symmetry correspondence matrix (§3.5)</source>
        <translation>对称对应矩阵（§3.5）</translation>
    </message>
    <message>
        <source>Point-level symmetric map</source>
        <translation>点级对称映射</translation>
    </message>
    <message>
        <source>Spectral analysis and clustering (§3.6)</source>
        <translation>谱分析与聚类（§3.6）</translation>
    </message>
    <message>
        <source>Finishing</source>
        <translation>收尾</translation>
    </message>
    <message>
        <source>Skeleton extraction: contraction (Cao et al. 2010)</source>
        <translation>骨架提取：收缩（Cao 等，2010）</translation>
    </message>
    <message>
        <source>Skeleton extraction: thinning (Cao et al. 2010)</source>
        <translation>骨架提取：细化（Cao 等，2010）</translation>
    </message>
    <message>
        <source>Skeleton extraction: detecting with each candidate</source>
        <translation>骨架提取：用每个候选骨架进行检测</translation>
    </message>
</context>
<context>
    <name>symskel::gui::RateCurvePlot</name>
    <message>
        <source>Correspondence rate</source>
        <translation>对应率</translation>
    </message>
    <message>
        <source>ε ÷ bounding-box diagonal</source>
        <translation>ε ÷ 包围盒对角线</translation>
    </message>
    <message>
        <source>ε ÷ √area</source>
        <translation>ε ÷ √面积</translation>
    </message>
    <message>
        <source>No evaluation yet.</source>
        <translation>尚无评估。</translation>
    </message>
    <message>
        <source>ε: error ÷ normalising length</source>
        <translation>ε：误差 ÷ 归一化长度</translation>
    </message>
    <message>
        <source>correspondence rate</source>
        <translation>对应率</translation>
    </message>
    <message>
        <source>%1%: %2</source>
        <translation>%1%：%2</translation>
    </message>
    <message>
        <source>ε = %1: %2 of the samples (diagonal)</source>
        <translation>ε = %1：样本的 %2（对角线）</translation>
    </message>
    <message>
        <source>%1 (√area)</source>
        <translation>%1（√面积）</translation>
    </message>
</context>
<context>
    <name>symskel::gui::SceneView</name>
    <message>
        <source>&amp;Reset View</source>
        <translation>重置视图(&amp;R)</translation>
    </message>
    <message>
        <source>Show the whole scene from the default direction</source>
        <translation>从默认方向显示整个场景</translation>
    </message>
    <message>
        <source>&amp;Fit View</source>
        <translation>适应视图(&amp;F)</translation>
    </message>
    <message>
        <source>Fit the whole scene into the view, keeping the direction</source>
        <translation>保持观察方向，使整个场景适应视图</translation>
    </message>
    <message>
        <source>View Along +&amp;X</source>
        <translation>沿 +X 方向观察(&amp;X)</translation>
    </message>
    <message>
        <source>View Along −X</source>
        <translation>沿 −X 方向观察</translation>
    </message>
    <message>
        <source>View Along +&amp;Y</source>
        <translation>沿 +Y 方向观察(&amp;Y)</translation>
    </message>
    <message>
        <source>View Along −Y</source>
        <translation>沿 −Y 方向观察</translation>
    </message>
    <message>
        <source>View Along +&amp;Z</source>
        <translation>沿 +Z 方向观察(&amp;Z)</translation>
    </message>
    <message>
        <source>View Along −Z</source>
        <translation>沿 −Z 方向观察</translation>
    </message>
    <message>
        <source>Look along this axis</source>
        <translation>沿此坐标轴方向观察</translation>
    </message>
    <message>
        <source>&amp;Parallel Projection</source>
        <translation>平行投影(&amp;P)</translation>
    </message>
    <message>
        <source>Orthographic instead of perspective projection</source>
        <translation>使用正交投影而非透视投影</translation>
    </message>
    <message>
        <source>&amp;Background Colour…</source>
        <translation>背景颜色(&amp;B)…</translation>
    </message>
    <message>
        <source>Choose the 3D view&apos;s background colour</source>
        <translation>选择三维视图的背景颜色</translation>
    </message>
    <message>
        <source>Background Colour</source>
        <translation>背景颜色</translation>
    </message>
    <message>
        <source>&amp;Gradient Background</source>
        <translation>渐变背景(&amp;G)</translation>
    </message>
    <message>
        <source>Shade the background top to bottom</source>
        <translation>背景自上而下渐变</translation>
    </message>
    <message>
        <source>&amp;Larger Points</source>
        <translation>增大点尺寸(&amp;L)</translation>
    </message>
    <message>
        <source>Draw the cloud&apos;s points larger</source>
        <translation>以更大的尺寸绘制点云中的点</translation>
    </message>
    <message>
        <source>&amp;Smaller Points</source>
        <translation>减小点尺寸(&amp;S)</translation>
    </message>
    <message>
        <source>Draw the cloud&apos;s points smaller</source>
        <translation>以更小的尺寸绘制点云中的点</translation>
    </message>
    <message>
        <source>Automatic Point Size</source>
        <translation>自动点尺寸</translation>
    </message>
    <message>
        <source>Choose the point size from the number of points</source>
        <translation>根据点数自动选择点尺寸</translation>
    </message>
    <message>
        <source>&amp;Cloud</source>
        <translation>点云(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Skeleton</source>
        <translation>骨架(&amp;S)</translation>
    </message>
    <message>
        <source>Node &amp;Pairs</source>
        <translation>节点对(&amp;P)</translation>
    </message>
    <message>
        <source>Point &amp;Map Lines</source>
        <translation>点映射连线(&amp;M)</translation>
    </message>
    <message>
        <source>&amp;Legend</source>
        <translation>图例(&amp;L)</translation>
    </message>
    <message>
        <source>Orientation &amp;Axes</source>
        <translation>方向坐标轴(&amp;A)</translation>
    </message>
    <message>
        <source>Show the point cloud</source>
        <translation>显示点云</translation>
    </message>
    <message>
        <source>Show the refined skeleton with its junctions and terminals</source>
        <translation>显示细化骨架及其分支节点和端点</translation>
    </message>
    <message>
        <source>Show the node pairs of the chosen filter stage as lines</source>
        <translation>以连线显示所选过滤阶段的节点对</translation>
    </message>
    <message>
        <source>Show the point-level symmetric map as lines (subsampled)</source>
        <translation>以连线显示点级对称映射（降采样）</translation>
    </message>
    <message>
        <source>Show the colour legend</source>
        <translation>显示颜色图例</translation>
    </message>
    <message>
        <source>Show the orientation axes</source>
        <translation>显示方向坐标轴</translation>
    </message>
    <message>
        <source>Plain</source>
        <translation>单色</translation>
    </message>
    <message>
        <source>Input Colour</source>
        <translation>输入颜色</translation>
    </message>
    <message>
        <source>Region</source>
        <translation>区域</translation>
    </message>
    <message>
        <source>Cluster</source>
        <translation>聚类</translation>
    </message>
    <message>
        <source>SDF</source>
        <translation>SDF</translation>
    </message>
    <message>
        <source>Distance to Partner</source>
        <translation>到对称点的距离</translation>
    </message>
    <message>
        <source>One colour for every point</source>
        <translation>所有点使用同一颜色</translation>
    </message>
    <message>
        <source>The colours stored in the cloud file</source>
        <translation>点云文件中存储的颜色</translation>
    </message>
    <message>
        <source>The symmetry region of each point&apos;s nearest sample</source>
        <translation>每个点的最近样本所属的对称区域</translation>
    </message>
    <message>
        <source>The spectral cluster (orbit) of each point&apos;s nearest sample</source>
        <translation>每个点的最近样本所属的谱聚类（轨道）</translation>
    </message>
    <message>
        <source>The approximate shape diameter (SDF) of each point&apos;s skeleton node</source>
        <translation>每个点对应骨架节点的近似形状直径（SDF）</translation>
    </message>
    <message>
        <source>Distance between the nearest sample and its symmetric partner, relative to the bounding-box diagonal</source>
        <translation>最近样本与其对称点之间的距离，相对于包围盒对角线</translation>
    </message>
    <message>
        <source>in no region</source>
        <translation>不属于任何区域</translation>
    </message>
    <message>
        <source>SDF of the skeleton node</source>
        <translation>骨架节点的 SDF</translation>
    </message>
    <message>
        <source>Distance to the partner (÷ diagonal)</source>
        <translation>到对称点的距离（÷ 对角线）</translation>
    </message>
    <message>
        <source>no partner</source>
        <translation>无对称点</translation>
    </message>
    <message numerus="yes">
        <source>junction (%n)</source>
        <translation>
            <numerusform>分支节点（%n）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>terminal (%n)</source>
        <translation>
            <numerusform>端点（%n）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>skeleton: %n branches</source>
        <translation>
            <numerusform>骨架：%n 条分支</numerusform>
        </translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>after Similarity</source>
        <translation>相似性过滤后</translation>
    </message>
    <message>
        <source>after Branch</source>
        <translation>分支过滤后</translation>
    </message>
    <message>
        <source>after Profile</source>
        <translation>距离分布过滤后</translation>
    </message>
    <message>
        <source>electors</source>
        <translation>选举者</translation>
    </message>
    <message>
        <source>electors&apos; pairs</source>
        <translation>选举者节点对</translation>
    </message>
    <message>
        <source>symmetric</source>
        <translation>对称</translation>
    </message>
    <message>
        <source>showing %1 of %2</source>
        <translation>显示 %2 中的 %1</translation>
    </message>
    <message>
        <source>node pairs, %1: %2</source>
        <translation>节点对，%1：%2</translation>
    </message>
    <message>
        <source>point map: %1 of %2 samples</source>
        <translation>点映射：%2 个样本中的 %1 个</translation>
    </message>
    <message>
        <source>selected node %1</source>
        <translation>选中节点 %1</translation>
    </message>
    <message>
        <source>selected pair %1 – %2</source>
        <translation>选中节点对 %1 – %2</translation>
    </message>
    <message>
        <source>selected region %1</source>
        <translation>选中区域 %1</translation>
    </message>
    <message numerus="yes">
        <source>%n selected samples</source>
        <translation>
            <numerusform>选中 %n 个样本</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 points</source>
        <translation>%1 个点</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>重置</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>适应</translation>
    </message>
    <message>
        <source>+X</source>
        <translation>+X</translation>
    </message>
    <message>
        <source>−X</source>
        <translation>−X</translation>
    </message>
    <message>
        <source>+Y</source>
        <translation>+Y</translation>
    </message>
    <message>
        <source>−Y</source>
        <translation>−Y</translation>
    </message>
    <message>
        <source>+Z</source>
        <translation>+Z</translation>
    </message>
    <message>
        <source>−Z</source>
        <translation>−Z</translation>
    </message>
    <message>
        <source>Parallel</source>
        <translation>平行投影</translation>
    </message>
    <message>
        <source>Background</source>
        <translation>背景</translation>
    </message>
    <message>
        <source>Gradient</source>
        <translation>渐变</translation>
    </message>
    <message>
        <source>Points +</source>
        <translation>点 +</translation>
    </message>
    <message>
        <source>Points −</source>
        <translation>点 −</translation>
    </message>
    <message>
        <source>Auto Size</source>
        <translation>自动大小</translation>
    </message>
    <message>
        <source>The cloud has no colours: plain</source>
        <translation>点云没有颜色：使用单色</translation>
    </message>
    <message>
        <source>%1 not computed yet: plain</source>
        <translation>%1 尚未计算：使用单色</translation>
    </message>
    <message numerus="yes">
        <source>Symmetry regions (%n), samples</source>
        <translation>
            <numerusform>对称区域（%n）· 样本数</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 self</source>
        <translation>%1 自对称</translation>
    </message>
    <message>
        <source>%1 ↔ %2</source>
        <translation>%1 ↔ %2</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>Clusters (K = %1), samples</source>
        <translation>聚类（K = %1）· 样本数</translation>
    </message>
    <message>
        <source>none · %1</source>
        <translation>无 · %1</translation>
    </message>
    <message>
        <source>The skeleton does not fit the cloud (position or scale):</source>
        <translation>骨架与点云不匹配（位置或尺度）：</translation>
    </message>
    <message>
        <source>is it this cloud&apos;s skeleton, in the same units?</source>
        <translation>这是该点云的骨架吗？单位是否一致？</translation>
    </message>
    <message>
        <source>Move &amp;Joints</source>
        <translation>移动关节(&amp;J)</translation>
    </message>
    <message>
        <source>Move Joints</source>
        <translation>移动关节</translation>
    </message>
    <message>
        <source>G</source>
        <translation>G</translation>
    </message>
    <message>
        <source>Drag the input skeleton&apos;s nodes in the 3D view (Esc cancels a drag)</source>
        <translation>在三维视图中拖动输入骨架的节点（按 Esc 取消拖动）</translation>
    </message>
    <message>
        <source>moving node %1 (Esc cancels)</source>
        <translation>正在移动节点 %1（按 Esc 取消）</translation>
    </message>
    <message>
        <source>drag a node to move it</source>
        <translation>拖动节点即可移动</translation>
    </message>
    <message>
        <source>Move joints: drag a node of the skeleton; the camera still turns elsewhere</source>
        <translation>移动关节：拖动骨架节点；在其他位置拖动仍可旋转视角</translation>
    </message>
    <message>
        <source>Move cancelled</source>
        <translation>已取消移动</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>误差</translation>
    </message>
    <message>
        <source>Error of the nearest sample&apos;s detected partner against the ground truth (File ▸ Load Ground Truth…), relative to the bounding-box diagonal</source>
        <translation>最近样本检测到的对称点相对于真值的误差（文件 ▸ 加载真值…），相对于包围盒对角线</translation>
    </message>
    <message>
        <source>Error along the mesh ÷ diagonal</source>
        <translation>沿网格的误差 ÷ 对角线</translation>
    </message>
    <message>
        <source>Error ÷ diagonal</source>
        <translation>误差 ÷ 对角线</translation>
    </message>
    <message>
        <source>≥ %1</source>
        <translation>≥ %1</translation>
    </message>
    <message>
        <source>no detected partner · %1</source>
        <translation>未检测到对称点 · %1</translation>
    </message>
    <message>
        <source>not evaluated (no true partner) · %1</source>
        <translation>未评估（无真实对称点）· %1</translation>
    </message>
    <message>
        <source>rate at 5%: %1 of %2 samples</source>
        <translation>5% 处对应率：%2 个样本的 %1</translation>
    </message>
    <message>
        <source>Sample %1 (point %2): no true partner, not evaluated</source>
        <translation>样本 %1（点 %2）：无真实对称点，未评估</translation>
    </message>
    <message>
        <source>Sample %1 (point %2): no detected partner; true partner %3</source>
        <translation>样本 %1（点 %2）：未检测到对称点；真实对称点 %3</translation>
    </message>
    <message>
        <source>Sample %1 (point %2): detected partner %3, true partner %4, error %5 of the diagonal</source>
        <translation>样本 %1（点 %2）：检测到的对称点 %3，真实对称点 %4，误差为对角线的 %5</translation>
    </message>
    <message>
        <source>Synthesized</source>
        <translation>合成点</translation>
    </message>
    <message>
        <source>The points added by completion (Completion panel) in orange, the scanned ones plain</source>
        <translation>补全（“补全”面板）添加的点显示为橙色，扫描得到的点为单色</translation>
    </message>
    <message>
        <source>Paint &amp;Hole</source>
        <translation>涂选孔洞(&amp;H)</translation>
    </message>
    <message>
        <source>Paint Hole</source>
        <translation>涂选孔洞</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>Paint the region of a hole on the cloud: drag with the brush, Shift+drag erases, Ctrl+drag selects a rectangle</source>
        <translation>在点云上涂选孔洞区域：用画笔拖动，Shift+拖动擦除，Ctrl+拖动框选矩形</translation>
    </message>
    <message>
        <source>Synthesized points</source>
        <translation>合成点</translation>
    </message>
    <message>
        <source>made by completion · %1</source>
        <translation>补全生成 · %1</translation>
    </message>
    <message>
        <source>scanned · %1</source>
        <translation>扫描得到 · %1</translation>
    </message>
    <message>
        <source>painted hole region: %1 points</source>
        <translation>涂选的孔洞区域：%1 个点</translation>
    </message>
    <message>
        <source>completion preview: %1 new points</source>
        <translation>补全预览：%1 个新点</translation>
    </message>
    <message numerus="yes">
        <source>completion: %n node pair(s) used, source → target</source>
        <translation>
            <numerusform>补全：使用了 %n 个节点对，源 → 目标</numerusform>
        </translation>
    </message>
    <message>
        <source>paint: drag · Shift erases · Ctrl selects a rectangle</source>
        <translation>涂选：拖动 · Shift 擦除 · Ctrl 框选矩形</translation>
    </message>
    <message>
        <source>Paint hole: drag over the points around the hole (Shift erases, Ctrl+drag selects a rectangle); the camera still turns with the other buttons</source>
        <translation>涂选孔洞：在孔洞周围的点上拖动（Shift 擦除，Ctrl+拖动框选矩形）；用其他鼠标键仍可旋转视角</translation>
    </message>
    <message>
        <source>No point was synthesized (Completion panel): plain</source>
        <translation>没有合成点（“补全”面板）：使用单色</translation>
    </message>
    <message>
        <source>map confidence: estimated rate %1 (neighbour distortion %2)</source>
        <translation>映射置信度：估计正确率 %1（邻域畸变 %2）</translation>
    </message>
    <message>
        <source>Unreliable map: estimated rate %1 &lt; %2.</source>
        <translation>映射不可靠：估计正确率 %1 &lt; %2。</translation>
    </message>
    <message>
        <source>Check the skeleton against the cloud;</source>
        <translation>请对照点云检查骨架；</translation>
    </message>
    <message>
        <source>the Clusters panel lists each region&apos;s confidence.</source>
        <translation>“聚类”面板列出各区域的置信度。</translation>
    </message>
    <message>
        <source>Open a skeleton file instead;</source>
        <translation>请改为打开骨架文件；</translation>
    </message>
    <message>
        <source>Orbits (%1, from %2 spectral clusters), samples</source>
        <translation>轨道（%1 个，由 %2 个谱聚类合并），样本</translation>
    </message>
    <message>
        <source>updating… (showing the previous result, dimmed)</source>
        <translation>更新中…（显示上一次结果，已变暗）</translation>
    </message>
    <message>
        <source>No skeleton: ▶ Detect (F5) extracts one,</source>
        <translation>无骨架：▶ 检测（F5）会提取一个，</translation>
    </message>
    <message>
        <source>or open the cloud&apos;s skeleton (File ▸ Open skeleton…).</source>
        <translation>或打开点云的骨架（文件 ▸ 打开骨架…）。</translation>
    </message>
    <message>
        <source>&amp;Measure</source>
        <translation>测量(&amp;M)</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>测量</translation>
    </message>
    <message>
        <source>D</source>
        <translation>D</translation>
    </message>
    <message>
        <source>Measure the distance between two points of the cloud: click one, then the other (Esc clears)</source>
        <translation>测量点云中两点之间的距离：先单击一点，再单击另一点（Esc 清除）</translation>
    </message>
    <message>
        <source>Completion: the cloud in grey</source>
        <translation>补全：点云以灰色显示</translation>
    </message>
    <message>
        <source>Measure: click two points of the cloud; the camera still turns with a drag</source>
        <translation>测量：单击点云中的两点；拖动仍可旋转相机</translation>
    </message>
    <message>
        <source>Distance between points %1 and %2: %3 (%4% of the diagonal)</source>
        <translation>点 %1 与点 %2 之间的距离：%3（对角线的 %4%）</translation>
    </message>
    <message>
        <source>(%1, %2, %3)</source>
        <translation>(%1, %2, %3)</translation>
    </message>
    <message>
        <source>Point %1</source>
        <translation>点 %1</translation>
    </message>
    <message>
        <source>region %1, the mirror of region %2</source>
        <translation>区域 %1，与区域 %2 互为镜像</translation>
    </message>
    <message>
        <source>region %1, self-symmetric</source>
        <translation>区域 %1，自对称</translation>
    </message>
    <message>
        <source>in no region (its sample is unassigned)</source>
        <translation>不属于任何区域（其样本未被分配）</translation>
    </message>
    <message>
        <source>no detection of this cloud yet: no partner</source>
        <translation>此点云尚未检测：没有对称点</translation>
    </message>
    <message>
        <source>partner point %1 · %2 (%3% of the diagonal)</source>
        <translation>对称点 %1 · %2（对角线的 %3%）</translation>
    </message>
    <message>
        <source>no detected partner</source>
        <translation>未检测到对称点</translation>
    </message>
    <message>
        <source>not evaluated</source>
        <translation>未评估</translation>
    </message>
    <message>
        <source>error %1% of the diagonal</source>
        <translation>误差为对角线的 %1%</translation>
    </message>
    <message>
        <source>no detected partner within reach</source>
        <translation>可达范围内没有检测到的对称点</translation>
    </message>
    <message>
        <source>true partner %1 · %2</source>
        <translation>真实对称点 %1 · %2</translation>
    </message>
    <message>
        <source>no true partner in the ground truth</source>
        <translation>真值中没有对称点</translation>
    </message>
    <message>
        <source>the map is defined on samples: through sample %1 (point %2)</source>
        <translation>映射定义在样本上：经由样本 %1（点 %2）</translation>
    </message>
    <message>
        <source>sample %1</source>
        <translation>样本 %1</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>距离</translation>
    </message>
    <message>
        <source>%1: point %2 (%3, %4, %5)</source>
        <translation>%1：点 %2 (%3, %4, %5)</translation>
    </message>
    <message>
        <source>A–B %1 (%2% of the diagonal)</source>
        <translation>A–B %1（对角线的 %2%）</translation>
    </message>
    <message>
        <source>click the second point</source>
        <translation>单击第二个点</translation>
    </message>
    <message>
        <source>Not loaded: the skeleton opened does not fit the cloud</source>
        <translation>未加载：打开的骨架与点云不匹配</translation>
    </message>
    <message>
        <source>(position or size: another shape, or other units?).</source>
        <translation>（位置或尺寸：是另一个形状，或单位不同？）。</translation>
    </message>
</context>
<context>
    <name>symskel::gui::SfeScatter</name>
    <message>
        <source>Symmetry factored embedding</source>
        <translation>对称因子嵌入</translation>
    </message>
    <message>
        <source>PC%1</source>
        <translation>PC%1</translation>
    </message>
    <message>
        <source>SFE component ψ%1 (λ = %2)</source>
        <translation>SFE 分量 ψ%1（λ = %2）</translation>
    </message>
    <message>
        <source>Region %1</source>
        <translation>区域 %1</translation>
    </message>
    <message>
        <source>Cluster %1</source>
        <translation>聚类 %1</translation>
    </message>
    <message>
        <source>No embedding yet: run the detection.</source>
        <translation>尚无嵌入：请运行检测。</translation>
    </message>
    <message>
        <source>No sample has SFE coordinates (no symmetric pairs).</source>
        <translation>没有样本具有 SFE 坐标（无对称节点对）。</translation>
    </message>
    <message>
        <source>Sample %1</source>
        <translation>样本 %1</translation>
    </message>
    <message>
        <source>No cluster</source>
        <translation>无聚类</translation>
    </message>
    <message>
        <source>No region</source>
        <translation>无区域</translation>
    </message>
    <message>
        <source>Region %1 (pair with region %2)</source>
        <translation>区域 %1（与区域 %2 成对）</translation>
    </message>
    <message>
        <source>Region %1 (self-symmetric)</source>
        <translation>区域 %1（自对称）</translation>
    </message>
    <message>
        <source>PC%1 · %2 % of variance</source>
        <translation>PC%1 · 方差占比 %2 %</translation>
    </message>
    <message>
        <source>Orbit %1</source>
        <translation>轨道 %1</translation>
    </message>
    <message>
        <source>(one of %1 samples on this spot)</source>
        <translation>（此处共 %1 个样本）</translation>
    </message>
    <message>
        <source>SFE cluster %1</source>
        <translation>SFE 聚类 %1</translation>
    </message>
    <message>
        <source>orbit %1</source>
        <translation>轨道 %1</translation>
    </message>
</context>
<context>
    <name>symskel::gui::SpectrumPlot</name>
    <message>
        <source>Spectrum and cluster count</source>
        <translation>谱与聚类数</translation>
    </message>
    <message>
        <source>Affinity eigenvalues</source>
        <translation>亲和矩阵特征值</translation>
    </message>
    <message>
        <source>SCM eigenvalues (SFE)</source>
        <translation>SCM 特征值（SFE）</translation>
    </message>
    <message>
        <source>Chosen count K</source>
        <translation>选定的聚类数 K</translation>
    </message>
    <message>
        <source>No spectrum yet: run the detection.</source>
        <translation>尚无谱：请运行检测。</translation>
    </message>
    <message>
        <source>index i</source>
        <translation>序号 i</translation>
    </message>
    <message>
        <source>eigenvalue λᵢ</source>
        <translation>特征值 λᵢ</translation>
    </message>
    <message>
        <source>gap λ%1 − λ%2 = %3</source>
        <translation>间隙 λ%1 − λ%2 = %3</translation>
    </message>
    <message>
        <source>Manual cluster count K = %1: no automatic criterion.</source>
        <translation>手动聚类数 K = %1：无自动准则。</translation>
    </message>
    <message>
        <source>eigengap λc − λc+1</source>
        <translation>特征间隙 λc − λc+1</translation>
    </message>
    <message>
        <source>alignment quality</source>
        <translation>对齐质量</translation>
    </message>
    <message>
        <source>cluster count c</source>
        <translation>聚类数 c</translation>
    </message>
    <message>
        <source>Affinity λ%1 = %2</source>
        <translation>亲和矩阵 λ%1 = %2</translation>
    </message>
    <message>
        <source>SCM λ%1 = %2</source>
        <translation>SCM λ%1 = %2</translation>
    </message>
    <message>
        <source>c = %1: score %2</source>
        <translation>c = %1：得分 %2</translation>
    </message>
</context>
<context>
    <name>symskel::gui::VoteMatrixPanel</name>
    <message>
        <source>Fit</source>
        <translation>适应窗口</translation>
    </message>
    <message>
        <source>Show the whole matrix (wheel: zoom around the cursor, drag: pan)</source>
        <translation>显示整个矩阵（滚轮：以光标为中心缩放，拖动：平移）</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>对数</translation>
    </message>
    <message>
        <source>Logarithmic colour scale: log(1 + votes)</source>
        <translation>对数颜色刻度：log(1 + 票数)</translation>
    </message>
    <message>
        <source>Threshold </source>
        <translation>阈值 </translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>导出…</translation>
    </message>
    <message>
        <source>Save the heatmap with its legend as PNG or SVG</source>
        <translation>将热力图及其图例保存为 PNG 或 SVG</translation>
    </message>
    <message>
        <source>Elector seed</source>
        <translation>选举者种子</translation>
    </message>
    <message>
        <source>Deviation D_E</source>
        <translation>偏差 D_E</translation>
    </message>
    <message>
        <source>Pairs |E|</source>
        <translation>节点对数 |E|</translation>
    </message>
    <message>
        <source>Vote</source>
        <translation>票数</translation>
    </message>
    <message>
        <source>Intrinsic deviation of the elector (Eq. 2)</source>
        <translation>选举者的内蕴偏差（式 2）</translation>
    </message>
    <message>
        <source>The seed and its supporting pairs Σ</source>
        <translation>种子节点对及其支撑节点对 Σ</translation>
    </message>
    <message>
        <source>Each elector casts one vote (weight 1) for every pair it contains (§3.4)</source>
        <translation>每个选举者为其包含的每个节点对投一票（权重 1）（§3.4）</translation>
    </message>
    <message>
        <source>Double-click an elector to select its seed pair</source>
        <translation>双击选举者以选中其种子节点对</translation>
    </message>
    <message>
        <source>Run the detection to see the vote matrix.</source>
        <translation>运行检测以查看投票矩阵。</translation>
    </message>
    <message>
        <source>Load a cloud and its skeleton, then run the detection to see the vote matrix.</source>
        <translation>加载点云及其骨架，然后运行检测以查看投票矩阵。</translation>
    </message>
    <message>
        <source>Click a cell to list the electors that voted for its node pair.</source>
        <translation>单击单元格以列出为其节点对投票的选举者。</translation>
    </message>
    <message numerus="yes">
        <source>Pair {%1, %2}: %n elector(s) voted for it (one vote each, §3.4)</source>
        <translation>
            <numerusform>节点对 {%1, %2}：%n 个选举者为其投票（每个一票，§3.4）</numerusform>
        </translation>
    </message>
    <message>
        <source> — symmetric pair</source>
        <translation> — 对称节点对</translation>
    </message>
    <message>
        <source>; the %1 with the smallest deviation are listed</source>
        <translation>；列出偏差最小的 %1 个</translation>
    </message>
    <message>
        <source>1 (seed)</source>
        <translation>1（种子）</translation>
    </message>
    <message>
        <source>1 (support)</source>
        <translation>1（支撑）</translation>
    </message>
    <message>
        <source>symmetric pair</source>
        <translation>对称节点对</translation>
    </message>
    <message>
        <source>above the threshold, removed by the row-ratio or consistency test</source>
        <translation>高于阈值，但被行比值或一致性检验剔除</translation>
    </message>
    <message>
        <source>below the threshold</source>
        <translation>低于阈值</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nodes %1 × %2&lt;/b&gt;&lt;br&gt;%3 votes (%4 × max)&lt;br&gt;%5</source>
        <translation>&lt;b&gt;节点 %1 × %2&lt;/b&gt;&lt;br&gt;%3 票（%4 × 最大值）&lt;br&gt;%5</translation>
    </message>
    <message>
        <source>Nodes %1 × %2: %3 votes (%4 × max) — %5</source>
        <translation>节点 %1 × %2：%3 票（%4 × 最大值）— %5</translation>
    </message>
    <message>
        <source>Hover a cell for its votes; click it to select the node pair.</source>
        <translation>悬停于单元格上查看票数；单击以选中该节点对。</translation>
    </message>
    <message>
        <source>SymSkel vote matrix</source>
        <translation>SymSkel 投票矩阵</translation>
    </message>
    <message>
        <source>Export vote matrix</source>
        <translation>导出投票矩阵</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG 图像 (*.png);;SVG 矢量图 (*.svg)</translation>
    </message>
    <message>
        <source>Vote matrix exported to %1</source>
        <translation>投票矩阵已导出到 %1</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>无法写入 %1。</translation>
    </message>
    <message>
        <source>Open the cloud&apos;s skeleton (File ▸ Open skeleton…) to see the vote matrix.</source>
        <translation>打开该点云的骨架（文件 ▸ 打开骨架…）以查看投票矩阵。</translation>
    </message>
    <message>
        <source>B%1</source>
        <translation>B%1</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;Branch %1&lt;/b&gt;: %n node(s), from node %2 to node %3</source>
        <translation>
            <numerusform>&lt;b&gt;分支 %1&lt;/b&gt;：%n 个节点，从节点 %2 到节点 %3</numerusform>
        </translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>Nodes on no branch</source>
        <translation>不在任何分支上的节点</translation>
    </message>
    <message>
        <source>Vote matrix (§3.4): %1 nodes, %2 symmetric pairs
Rows and columns: skeleton nodes, branch after branch (B0, B1, … as in the 3D view)</source>
        <translation>投票矩阵（§3.4）：%1 个节点，%2 个对称节点对
行与列：骨架节点，按分支依次排列（B0、B1、…，与三维视图一致）</translation>
    </message>
</context>
</TS>
